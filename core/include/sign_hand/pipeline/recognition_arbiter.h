// Arbitration between the static and the dynamic path (post-processing, both paths on).
//
// A gesture such as "one" (5 -> 1 -> 5) holds a handshape for most of a second; the static
// path, seeing a still hand, reports that handshape as a posture before the spotter, which
// needs the whole gesture, can report the gesture. The arbiter holds each posture back for at
// least static_holdoff_s, and longer while the spotter is still matching movement that
// contains it (GestureSpotter::matchingFrom(), or a candidate awaiting confirmation): a
// posture held between two ordinary transitions sits in windows that are mostly still, which
// the spotter leaves to the static side, so it goes after the hold-off; a posture inside a
// gesture waits until the gesture is reported, which cancels it (counted as superseded). With
// static_holdoff_s = 0 and no spotter, postures pass at once.
//
// Order is kept: postures go out oldest first, and a reported gesture first releases the
// postures that came before it, so the motors never play an older posture over a newer
// gesture.
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include "sign_hand/pipeline/events.h"

namespace sign_hand::core {

struct ArbiterOptions {
  double static_holdoff_s = 3.0;  // s a posture waits for a gesture that might contain it
  // A gesture "covers" frames this close to its matched ends too. Wider slack catches more of
  // a gesture's slow start, but the matched span can begin in the transition into the gesture,
  // and then a wide slack swallows the posture held before it (0.8 s lost 7 % of postures on
  // the mixed sessions; 0.3 s none).
  double slack_s = 0.3;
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
  // A reported gesture: cancels the waiting postures it covers and returns those before it,
  // oldest first, to be published ahead of the gesture.
  std::vector<RecognisedPosture> addGesture(const SpottedGesture& gesture);
  // The postures whose wait is over at `now` (s, the newest frame's stamp), oldest first.
  // `pending`: the spotter's unconfirmed candidate, whose span keeps postures inside it waiting;
  // `matching_from`: postures after this stamp lie in movement still being matched and wait.
  std::vector<RecognisedPosture> release(double now, const std::optional<SpottedGesture>& pending,
                                         double matching_from = std::numeric_limits<double>::infinity());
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
