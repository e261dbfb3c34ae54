// Scores a live run against a recording's ground truth: the demo's summary and the
// end-to-end rostest both use it.
//
// Each ground-truth span of a held posture should produce exactly one event whose source frame
// lies inside the span. A span is "correct" when its first accepted event has the span's
// label; "wrong" when it has another; "rejected" when only rejected events came; "missed" when
// none came. Events outside any posture span (during transitions) are "spurious".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sign_hand::eval {

struct TruthSpan {
  std::int64_t first_frame_id = 0;
  std::int64_t last_frame_id = 0;
  std::string label;  // "" for transitions
};

struct RecognitionEvent {
  std::int64_t source_frame_id = 0;
  std::string label;
  bool rejected = false;
};

struct SessionScore {
  int spans = 0;
  int correct = 0;
  int wrong = 0;
  int rejected = 0;
  int missed = 0;
  int spurious = 0;                     // events in transitions or outside every span
  int duplicates = 0;                   // further accepted events inside an already-answered span
  std::vector<std::string> expected;    // posture labels in order
  std::vector<std::string> recognised;  // accepted event labels in order
  double accuracyPercent() const { return spans ? 100.0 * correct / spans : 0.0; }
};

SessionScore scoreSession(const std::vector<TruthSpan>& truth,
                          const std::vector<RecognitionEvent>& events);

// Latency statistics, in the unit given (the caller's: the demo uses milliseconds).
struct LatencyStats {
  std::size_t count = 0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};
LatencyStats latencyStats(std::vector<double> samples);

}  // namespace sign_hand::eval
