// How the simulated hand moves between two poses: the minimum-jerk profile (how people move
// between two still points) and a joint-space blend, shared by the posture transitions, the
// gestures' keyframes and the hand's re-positioning.
#pragma once

#include <algorithm>

#include "sign_hand/sim/hand_model.h"

namespace sign_hand::sim {

// 0 -> 1 over u in [0, 1] (clamped), with zero velocity and acceleration at both ends.
inline double minimumJerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

// (1 - s) a + s b, joint by joint.
inline HandPose blendPoses(const HandPose& a, const HandPose& b, double s) {
  HandPose out;
  for (int f = 0; f < core::kFingerCount; ++f)
    for (int d = 0; d < kDofCount; ++d)
      out.fingers[f][d] = (1.0 - s) * a.fingers[f][d] + s * b.fingers[f][d];
  return out;
}

}  // namespace sign_hand::sim
