#include "sign_hand/pipeline/posture_debouncer.h"

#include <map>

namespace sign_hand::core {

void PostureDebouncer::reset() {
  window_.clear();
  have_reported_ = false;
  reported_label_ = -2;
  in_break_ = false;
}

void PostureDebouncer::addGap(double stamp, Gap gap) {
  window_.clear();
  if (gap == Gap::kDrift) {
    in_break_ = false;
    return;
  }
  if (!in_break_) {
    in_break_ = true;
    break_has_motion_ = false;
    break_start_ = stamp;
  }
  break_has_motion_ = break_has_motion_ || gap == Gap::kMotion;
  const double lasted = stamp - break_start_;
  const double needed = break_has_motion_ ? options_.rearm_after_s : options_.rearm_after_absence_s;
  if (have_reported_ && lasted >= needed) {
    have_reported_ = false;
    reported_label_ = -2;
  }
}

std::optional<PostureEvent> PostureDebouncer::addAnswer(int label, double confidence) {
  in_break_ = false;
  window_.push_back({label, confidence});
  if (static_cast<int>(window_.size()) > options_.window_frames) window_.pop_front();
  if (static_cast<int>(window_.size()) < options_.window_frames) return std::nullopt;

  std::map<int, std::pair<int, double>> tally;  // label -> (count, confidence sum)
  for (const Answer& a : window_) {
    auto& t = tally[a.label];
    ++t.first;
    t.second += a.confidence;
  }
  int best = -2;
  int best_count = 0;
  for (const auto& [l, t] : tally) {
    if (t.first > best_count) {
      best = l;
      best_count = t.first;
    }
  }
  if (best_count < options_.min_fraction * options_.window_frames) return std::nullopt;
  if (have_reported_ && reported_label_ == best) return std::nullopt;

  PostureEvent ev;
  ev.label = best;
  ev.rejected = best < 0;
  ev.confidence = tally[best].second / best_count;
  have_reported_ = true;
  reported_label_ = best;
  return ev;
}

}  // namespace sign_hand::core
