// Moving-average refinement of thesis 4.2: fingertip and palm positions averaged over a window
// of frames to suppress distal-phalanx jitter. Directions and normals are averaged and
// re-normalised; the frame id and stamp of the result are those of the newest frame.
//
// Two forms: BlockAverager for training (non-overlapping blocks, as the thesis' "average of
// every 100 frames"), SlidingAverager for the live stream (the still frames of the last
// window_s seconds, so the smoothing is the same at any frame rate).
#pragma once

#include <cstddef>
#include <deque>
#include <iterator>
#include <optional>
#include <vector>

#include "sign_hand/frame.h"

namespace sign_hand::core {

// Averages the frames in [first, last) into one (non-empty range required).
template <typename It>
HandFrame averageFrames(It first, It last);

class BlockAverager {
 public:
  explicit BlockAverager(std::size_t block) : block_(block ? block : 1) {}
  // Returns the block's average when the block_th frame arrives.
  std::optional<HandFrame> add(const HandFrame& frame);
  void reset() { buffer_.clear(); }

 private:
  std::size_t block_;
  std::vector<HandFrame> buffer_;
};

// Each frame stands for one frame interval (estimated from the stamps in the window): the
// window holds the newest frames that cover window_s (at 120 frames/s, 0.05 s is 6 frames; at
// 60, 3) and is full once they do. window_s <= 0: every frame alone. Stamps must not go
// backwards (the caller resets it at a discontinuity).
class SlidingAverager {
 public:
  explicit SlidingAverager(double window_s) : window_s_(window_s) {}
  // Adds a frame; returns the average once the window is full.
  std::optional<HandFrame> add(const HandFrame& frame);
  void reset();
  std::size_t size() const { return frames_.size(); }

 private:
  double window_s_;
  std::deque<HandFrame> frames_;
};

namespace detail {
void zeroAccumulators(HandFrame& out);
void accumulate(HandFrame& out, const HandFrame& f);
void finishAverage(HandFrame& out, std::size_t count);
}  // namespace detail

template <typename It>
HandFrame averageFrames(It first, It last) {
  HandFrame out = *std::prev(last);  // identity, flags and side of the newest frame
  detail::zeroAccumulators(out);
  std::size_t count = 0;
  for (It it = first; it != last; ++it, ++count) detail::accumulate(out, *it);
  detail::finishAverage(out, count);
  return out;
}

}  // namespace sign_hand::core
