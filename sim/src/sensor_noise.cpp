#include "sign_hand/sim/sensor_noise.h"

#include <cmath>

#include "sign_hand/sim/placement.h"

namespace sign_hand::sim {
namespace {

// Finger-level noise grows toward the tip: the SDK's model is anchored at the palm.
constexpr double kAlongFinger[core::kJointCount] = {0.2, 0.4, 0.7, 0.9, 1.0};

}  // namespace

SensorNoise::SensorNoise(const TrackingParams& params, Rng& rng)
    : p_(params), hand_(params.position_noise_tau_s, 1.0 / params.fps, rng) {
  const double dt = 1.0 / params.fps;
  for (int f = 0; f < core::kFingerCount; ++f)
    finger_.emplace_back(params.position_noise_tau_s, dt, rng);
  for (int j = 0; j < core::kFingerCount * core::kJointCount; ++j)
    joint_.emplace_back(params.position_noise_tau_s, dt, rng);
}

double SensorNoise::sigma(const core::Vec3& palm) const {
  const double d = palm.norm() / p_.reference_distance_m;
  const double off = offAxisAngle(palm) / (M_PI / 4.0);
  return p_.position_sd_m * std::pow(d, p_.distance_exponent) *
         (1.0 + p_.off_axis_gain * off * off);
}

void SensorNoise::apply(HandJoints& joints, core::Vec3& palm, Rng& rng) {
  if (!p_.enabled) return;
  const double s = sigma(palm);
  const core::Vec3 hand = s * p_.hand_noise_share * hand_.next(rng);
  auto white = [&]() -> core::Vec3 {
    return p_.white_noise_sd_m * core::Vec3(rng.normal(), rng.normal(), rng.normal());
  };
  palm += hand + white();
  for (int f = 0; f < core::kFingerCount; ++f) {
    const core::Vec3 finger = s * p_.finger_noise_share * finger_[f].next(rng);
    for (int j = 0; j < core::kJointCount; ++j) {
      const core::Vec3 own = s * p_.joint_noise_share * joint_[f * core::kJointCount + j].next(rng);
      joints[f][j] += hand + kAlongFinger[j] * finger + own + white();
    }
  }
}

}  // namespace sign_hand::sim
