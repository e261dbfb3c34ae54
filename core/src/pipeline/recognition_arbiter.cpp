#include "sign_hand/pipeline/recognition_arbiter.h"

#include <stdexcept>

namespace sign_hand::core {

RecognitionArbiter::RecognitionArbiter(const ArbiterOptions& options) : options_(options) {
  if (!(options_.static_holdoff_s >= 0.0) || !(options_.slack_s >= 0.0))
    throw std::invalid_argument("RecognitionArbiter: static_holdoff_s and slack_s must be >= 0");
}

bool RecognitionArbiter::covers(const SpottedGesture& g, const RecognisedPosture& p) const {
  return p.stamp >= g.first_stamp - options_.slack_s && p.stamp <= g.last_stamp + options_.slack_s;
}

void RecognitionArbiter::addPosture(const RecognisedPosture& posture) {
  ++counters_.postures_in;
  queue_.push_back(posture);
}

std::vector<RecognisedPosture> RecognitionArbiter::addGesture(const SpottedGesture& gesture) {
  std::vector<RecognisedPosture> before;
  for (auto it = queue_.begin(); it != queue_.end();) {
    if (covers(gesture, *it)) {
      ++counters_.postures_superseded;
      it = queue_.erase(it);
    } else if (it->stamp < gesture.first_stamp) {
      before.push_back(*it);
      it = queue_.erase(it);
    } else {
      ++it;
    }
  }
  counters_.postures_released += before.size();
  return before;
}

std::vector<RecognisedPosture> RecognitionArbiter::release(double now, const std::optional<SpottedGesture>& pending,
                                                           double matching_from) {
  std::vector<RecognisedPosture> out;
  while (!queue_.empty()) {
    const RecognisedPosture& p = queue_.front();
    if (now - p.stamp < options_.static_holdoff_s) break;
    if (pending && covers(*pending, p)) break;  // keep the order: later ones wait too
    if (p.stamp + options_.slack_s >= matching_from) break;
    out.push_back(p);
    queue_.pop_front();
  }
  counters_.postures_released += out.size();
  return out;
}

std::vector<RecognisedPosture> RecognitionArbiter::flush() {
  std::vector<RecognisedPosture> out(queue_.begin(), queue_.end());
  queue_.clear();
  counters_.postures_released += out.size();
  return out;
}

}  // namespace sign_hand::core
