#include "sign_hand/eval/session_score.h"

#include <algorithm>
#include <cmath>

namespace sign_hand::eval {

SessionScore scoreSession(const std::vector<TruthSpan>& truth,
                          const std::vector<RecognitionEvent>& events) {
  SessionScore s;
  std::vector<TruthSpan> spans = truth;
  std::sort(spans.begin(), spans.end(), [](const TruthSpan& a, const TruthSpan& b) {
    return a.first_frame_id < b.first_frame_id;
  });
  struct Outcome {
    bool answered = false;
    bool had_rejected = false;
  };
  std::vector<Outcome> outcome(spans.size());
  for (const TruthSpan& t : spans)
    if (!t.label.empty()) s.expected.push_back(t.label);

  for (const RecognitionEvent& e : events) {
    if (!e.rejected) s.recognised.push_back(e.label);
    // The span containing the event's source frame (spans do not overlap).
    auto it =
        std::upper_bound(spans.begin(), spans.end(), e.source_frame_id,
                         [](std::int64_t id, const TruthSpan& t) { return id < t.first_frame_id; });
    if (it == spans.begin()) {
      ++s.spurious;
      continue;
    }
    --it;
    const std::size_t k = static_cast<std::size_t>(it - spans.begin());
    if (e.source_frame_id > it->last_frame_id || it->label.empty()) {
      if (!e.rejected) ++s.spurious;
      continue;
    }
    Outcome& o = outcome[k];
    if (e.rejected) {
      o.had_rejected = true;
      continue;
    }
    if (o.answered) {
      ++s.duplicates;
      continue;
    }
    o.answered = true;
    if (e.label == it->label)
      ++s.correct;
    else
      ++s.wrong;
  }
  for (std::size_t k = 0; k < spans.size(); ++k) {
    if (spans[k].label.empty()) continue;
    ++s.spans;
    if (!outcome[k].answered) {
      if (outcome[k].had_rejected)
        ++s.rejected;
      else
        ++s.missed;
    }
  }
  return s;
}

LatencyStats latencyStats(std::vector<double> v) {
  LatencyStats st;
  st.count = v.size();
  if (v.empty()) return st;
  std::sort(v.begin(), v.end());
  auto quantile = [&v](double q) {
    // Nearest-rank: the smallest sample with at least q of the samples at or below it.
    const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
  };
  st.median = quantile(0.5);
  st.p99 = quantile(0.99);
  st.max = v.back();
  return st;
}

}  // namespace sign_hand::eval
