// Arbitration between the static and the dynamic path (post-processing, both paths on).
//
// A gesture such as "one" (5 -> 1 -> 5) holds a handshape for most of a second; the static
// path, seeing a still hand, reports that handshape as a posture before the spotter, which
// needs the whole gesture, can report the gesture. The arbiter holds each posture back for
// static_holdoff_s and then releases it unless a gesture covers its frame: a reported gesture
// cancels the postures inside it (counted as superseded), and a gesture candidate still
// awaiting confirmation that covers it keeps it waiting. With static_holdoff_s = 0 postures
// pass at once (the thesis' behaviour: both paths publish, a gesture report follows).
//
// Released postures keep their order; a gesture is passed through by the caller at once.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"

namespace sign_hand::core {

struct ArbiterOptions {
  double static_holdoff_s = 3.0;  // s a posture waits for a gesture that might contain it
  double slack_s = 0.3;           // a gesture "covers" frames this close to its ends too
};

struct ArbiterCounters {
  std::uint64_t postures_in = 0;
  std::uint64_t postures_released = 0;
  std::uint64_t postures_superseded = 0;  // inside a reported gesture: dropped
};

class RecognitionArbiter {
 public:
  explicit RecognitionArbiter(const ArbiterOptions& options = {});

  void addPosture(const RecognisedPosture& posture);
  // A reported gesture: cancels the waiting postures it covers.
  void addGesture(const SpottedGesture& gesture);
  // The postures whose wait is over at `now` (s, the newest frame's stamp), oldest first.
  // `pending`: the spotter's unconfirmed candidate, whose span keeps postures inside it waiting.
  std::vector<RecognisedPosture> release(double now, const std::optional<SpottedGesture>& pending);
  // The stream ended: everything still waiting is released (a gesture that never came).
  std::vector<RecognisedPosture> flush();

  std::size_t waiting() const { return queue_.size(); }
  const ArbiterCounters& counters() const { return counters_; }

 private:
  bool covers(const SpottedGesture& g, const RecognisedPosture& p) const;
  ArbiterOptions options_;
  std::deque<RecognisedPosture> queue_;
  ArbiterCounters counters_;
};

}  // namespace sign_hand::core
