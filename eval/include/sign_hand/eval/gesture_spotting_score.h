// Scores continuous gesture spotting against a recording's ground truth (the mixed sessions'
// KIND_DYNAMIC spans): precision and recall, the figures the dynamic issue asks for.
//
// A reported gesture covers a run of frames (the window the spotter matched, trimmed). It
// belongs to the dynamic span it overlaps most, if that overlap is at least `min_overlap` of
// the shorter of the two; otherwise it is a false alarm (idle or unknown movement, or a
// posture, taken for a gesture). Per span, the first report decides: right label = correct,
// another = wrong; later reports on the same span are duplicates. Spans without any report
// are missed.
//   precision = correct / reports      recall = correct / spans
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sign_hand::eval {

struct FrameSpan {
  std::int64_t first_frame_id = 0;  // inclusive
  std::int64_t last_frame_id = 0;   // inclusive
  std::string label;
  std::int64_t length() const { return last_frame_id - first_frame_id + 1; }
};

struct SpottingScore {
  int spans = 0;
  int reports = 0;
  int correct = 0;
  int wrong = 0;
  int missed = 0;
  int false_alarms = 0;
  int duplicates = 0;
  std::vector<std::string> expected;    // gesture labels in order
  std::vector<std::string> recognised;  // reported labels in order
  double precisionPercent() const { return reports ? 100.0 * correct / reports : 0.0; }
  double recallPercent() const { return spans ? 100.0 * correct / spans : 0.0; }
  void add(const SpottingScore& other);  // sums counts, concatenates the label lists
};

// truth: the gesture spans, in order; reports: in the order they were made.
SpottingScore scoreSpotting(const std::vector<FrameSpan>& truth,
                            const std::vector<FrameSpan>& reports, double min_overlap = 0.5);

}  // namespace sign_hand::eval
