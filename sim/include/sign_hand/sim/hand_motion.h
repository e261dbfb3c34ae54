// The signer's hand is never quite still: slow drift, tremor, and the occasional quick
// re-positioning. Applied to the held placement each frame.
#pragma once

#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/smooth_noise.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

class HandMotion {
 public:
  HandMotion(const TrackingParams& params, Rng& rng);
  // This frame's placement: `held` moved by drift, tremor and re-positioning. Advances 1/fps.
  HandPlacement next(const HandPlacement& held, Rng& rng);

 private:
  TrackingParams p_;
  double dt_;
  double t_ = 0.0;
  SmoothNoise3 drift_;
  SmoothNoise3 turn_;
  core::Vec3 tremor_phase_ = core::Vec3::Zero();
  // Re-positioning: a minimum-jerk move from `from_` to `to_` starting at `move_start_`.
  core::Vec3 from_ = core::Vec3::Zero();
  core::Vec3 to_ = core::Vec3::Zero();
  double move_start_ = -1e9;
};

}  // namespace sign_hand::sim
