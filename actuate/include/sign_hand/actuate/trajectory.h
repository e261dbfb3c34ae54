// A dynamic gesture as the motors play it: timed keyframes of joint targets for one joint group
// (five fingers or the wrist), with smooth interpolation between them. Built and validated by
// TrajectoryTable (trajectory_table.h) from config/trajectories.yaml; sampled by
// TrajectoryPlayer (trajectory_player.h).
#pragma once

#include <vector>

namespace sign_hand::actuate {

struct Keyframe {
  double time = 0.0;            // s after the gesture starts; the first keyframe is at 0
  std::vector<double> targets;  // jointCount(group) values in [0,1]
};

// Minimum-jerk blend 10s^3 - 15s^4 + 6s^5 of s in [0,1] (clamped): starts and ends with zero
// velocity and acceleration, so a servo that follows the samples does not jerk at keyframes, and
// it is monotone, so no joint overshoots the range between two keyframes.
double minimumJerk(double s);

struct Trajectory {
  std::vector<Keyframe> keyframes;  // times strictly increasing, keyframes[0].time == 0

  double duration() const { return keyframes.empty() ? 0.0 : keyframes.back().time; }

  // The targets at `t` s: exactly a keyframe's targets at its time (and the first/last one
  // before/after the trajectory), a per-joint minimum-jerk blend between two keyframes.
  std::vector<double> sample(double t) const;
};

}  // namespace sign_hand::actuate
