#include "sign_hand/postprocess/posture_debouncer.h"

#include <map>

namespace sign_hand::core {

void PostureDebouncer::reset() {
  window_.clear();
  have_reported_ = false;
  reported_label_ = -2;
  in_break_ = false;
}

void PostureDebouncer::addGap(double stamp, bool clear_break) {
  // Any gap clears the window (the hold is interrupted); only a clear break lasting
  // rearm_after_s re-arms the last reported posture.
  window_.clear();
  if (!clear_break) {
    in_break_ = false;
    return;
  }
  if (!in_break_) {
    in_break_ = true;
    break_start_ = stamp;
  }
  if (have_reported_ && stamp - break_start_ >= options_.rearm_after_s) {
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
