// Communication interruptions (thesis 3.3.2): runs of frames in which the device reports no
// usable hand, rare inside a recording and likelier at its start and end.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "sign_hand/sim/random.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

class Dropouts {
 public:
  explicit Dropouts(const TrackingParams& params) : p_(params) {}
  // Plans the edge runs of a recording of `frames` frames (<= 0: open-ended, start edge only).
  void beginRecording(int frames, Rng& rng);
  // Whether the next frame is dropped; advances one frame.
  bool next(Rng& rng);
  // Drops the next `frames` frames whatever else happens, faults enabled or not (the hand is
  // out of the field of view).
  void dropNext(int frames) { remaining_ = std::max(remaining_, frames); }

 private:
  TrackingParams p_;
  int frame_ = 0;
  int remaining_ = 0;
  std::vector<std::pair<int, int>> planned_;  // [first, last) frames
};

}  // namespace sign_hand::sim
