#include "sign_hand/eval/gesture_spotting_score.h"

#include <algorithm>

namespace sign_hand::eval {

void SpottingScore::add(const SpottingScore& o) {
  spans += o.spans;
  reports += o.reports;
  correct += o.correct;
  wrong += o.wrong;
  missed += o.missed;
  false_alarms += o.false_alarms;
  duplicates += o.duplicates;
  expected.insert(expected.end(), o.expected.begin(), o.expected.end());
  recognised.insert(recognised.end(), o.recognised.begin(), o.recognised.end());
}

SpottingScore scoreSpotting(const std::vector<FrameSpan>& truth,
                            const std::vector<FrameSpan>& reports, double min_overlap) {
  SpottingScore s;
  s.spans = static_cast<int>(truth.size());
  s.reports = static_cast<int>(reports.size());
  for (const auto& t : truth) s.expected.push_back(t.label);
  std::vector<int> answered(truth.size(), 0);  // 0 none, 1 correct, 2 wrong
  for (const auto& r : reports) {
    s.recognised.push_back(r.label);
    int best = -1;
    std::int64_t best_overlap = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const std::int64_t o = std::min(r.last_frame_id, truth[i].last_frame_id) -
                             std::max(r.first_frame_id, truth[i].first_frame_id) + 1;
      if (o > best_overlap) {
        best_overlap = o;
        best = static_cast<int>(i);
      }
    }
    if (best < 0 || best_overlap < min_overlap * static_cast<double>(
                                                     std::min(r.length(), truth[best].length()))) {
      ++s.false_alarms;
      continue;
    }
    if (answered[best]) {
      ++s.duplicates;
      continue;
    }
    answered[best] = r.label == truth[best].label ? 1 : 2;
    if (answered[best] == 1)
      ++s.correct;
    else
      ++s.wrong;
  }
  s.missed = static_cast<int>(std::count(answered.begin(), answered.end(), 0));
  return s;
}

}  // namespace sign_hand::eval
