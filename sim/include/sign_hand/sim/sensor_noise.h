// The device's position noise on the reported joints (device frame): correlated noise shared by
// the whole hand, by each finger and by each joint, growing with distance and off-axis angle.
#pragma once

#include <vector>

#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/smooth_noise.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

class SensorNoise {
 public:
  SensorNoise(const TrackingParams& params, Rng& rng);
  // Noise standard deviation per axis for a palm at this device-frame position, m.
  double sigma(const core::Vec3& palm_position) const;
  // Adds this frame's noise to the joints and the palm centre; advances 1/fps.
  void apply(HandJoints& joints, core::Vec3& palm_position, Rng& rng);

 private:
  TrackingParams p_;
  SmoothNoise3 hand_;
  std::vector<SmoothNoise3> finger_;  // kFingerCount
  std::vector<SmoothNoise3> joint_;   // kFingerCount x kJointCount
};

}  // namespace sign_hand::sim
