#include "sign_hand/sim/occlusion_guesses.h"

#include <algorithm>
#include <cmath>

#include "sign_hand/sim/finger_faults.h"

namespace sign_hand::sim {
namespace {

constexpr int kThumb = static_cast<int>(core::FingerType::kThumb);

}  // namespace

OcclusionGuesses::OcclusionGuesses(const HandModel& model, const SubjectParams& subject,
                                   const TrackingParams& params)
    : model_(model), subject_(subject), p_(params), dt_(1.0 / params.fps) {}

FingerAngles OcclusionGuesses::relaxed(int finger) {
  // A hand at rest: the long fingers lightly flexed (~20/25/15 deg), the thumb beside the
  // index. Assumption (docs/simulator.md): the SDK's model leans toward such a neutral hand
  // when the image has nothing to fit.
  if (finger == kThumb) return {0.35, 0.2, 0.15, 0.1};
  return {0.0, 0.35, 0.45, 0.25};
}

double OcclusionGuesses::weight(int f) const {
  const Stretch& s = stretch_[f];
  if (s.start < 0.0) return 0.0;
  const double since = t_ - s.start, until = s.start + s.duration - t_;
  const double ramp = std::max(p_.occlusion_guess_ramp_s, dt_);
  return p_.occlusion_guess_weight * std::clamp(std::min(since, until) / ramp, 0.0, 1.0);
}

int OcclusionGuesses::apply(HandJoints& joints, const HandPose& pose, double roll, Rng& rng) {
  t_ += dt_;
  // Rigid printed fingers do not hide behind each other (as FingerFaults): no guesses for RRI.
  if (!p_.enabled || !p_.occlusion_guesses || subject_.robot) return 0;
  int hidden = 0;
  const double edge_on = p_.occlusion_guess_roll_gain * std::abs(std::sin(roll));
  for (int f = 0; f < core::kFingerCount; ++f) {
    Stretch& s = stretch_[f];
    if (s.start >= 0.0 && t_ > s.start + s.duration) s.start = -1.0;
    if (s.start < 0.0) {
      // A curled finger sits behind its neighbours or the palm; a hand turned edge-on lines
      // the fingers up behind each other.
      const double exposure =
          p_.occlusion_guess_base + FingerFaults::curl(f, pose.fingers[f]) + edge_on;
      if (rng.chance(p_.occlusion_guess_rate_hz * exposure * dt_)) {
        s.start = t_;
        s.duration =
            rng.uniform(p_.occlusion_guess_duration_min_s, p_.occlusion_guess_duration_max_s);
        for (double& e : s.error) e = rng.normal(0.0, p_.occlusion_guess_error_sd_rad);
      }
    }
    const double w = weight(f);
    if (w <= 0.0) continue;
    const FingerAngles& q = pose.fingers[f];
    const FingerAngles rest = relaxed(f);
    FingerAngles guess;
    for (int d = 0; d < kDofCount; ++d) guess[d] = (1.0 - w) * q[d] + w * (rest[d] + s.error[d]);
    // The SDK's model keeps its own joint limits: the guess is always a possible finger.
    joints[f] = model_.forwardFinger(f, model_.clamp(f, guess), subject_.shape);
    ++hidden;
  }
  return hidden;
}

}  // namespace sign_hand::sim
