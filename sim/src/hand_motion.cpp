#include "sign_hand/sim/hand_motion.h"

#include <algorithm>
#include <cmath>

#include "sign_hand/sim/pose_interpolation.h"

namespace sign_hand::sim {

HandMotion::HandMotion(const TrackingParams& params, Rng& rng)
    : p_(params),
      dt_(1.0 / params.fps),
      drift_(params.drift_tau_s, 1.0 / params.fps, rng),
      turn_(params.drift_tau_s, 1.0 / params.fps, rng) {
  for (int i = 0; i < 3; ++i) tremor_phase_[i] = rng.uniform(0.0, 2.0 * M_PI);
}

HandPlacement HandMotion::next(const HandPlacement& held, Rng& rng) {
  t_ += dt_;
  if (!p_.enabled) return held;
  const core::Vec3 drift = p_.drift_sd_m * drift_.next(rng);
  const core::Vec3 turn = p_.drift_rotation_sd_rad * turn_.next(rng);
  core::Vec3 tremor;
  for (int i = 0; i < 3; ++i)
    tremor[i] = p_.tremor_amplitude_m *
                std::sin(2.0 * M_PI * p_.tremor_frequency_hz * t_ + tremor_phase_[i]);

  const bool moving = t_ - move_start_ < p_.adjustment_duration_s;
  if (!moving && rng.chance(p_.adjustment_rate_hz * dt_)) {
    from_ = to_;
    // A new resting offset near the held position, not a random walk away from it.
    for (int i = 0; i < 3; ++i) to_[i] = rng.normal(0.0, p_.adjustment_size_m);
    move_start_ = t_;
  }
  const double s = minimumJerk((t_ - move_start_) / p_.adjustment_duration_s);
  const core::Vec3 adjustment = from_ + s * (to_ - from_);
  return perturbed(held, drift + tremor + adjustment, turn);
}

}  // namespace sign_hand::sim
