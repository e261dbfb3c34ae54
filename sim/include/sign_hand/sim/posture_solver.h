// Turns a library posture into one subject's joint angles: style (curl, spread, habitual
// flexion), enslaving of neighbouring fingers, recording-to-recording variation, joint limits,
// and the thumb's reach solved by inverse kinematics on the subject's own hand.
#pragma once

#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/posture_library.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/subject.h"

namespace sign_hand::sim {

struct ThumbIkParams {
  int max_iterations = 60;
  double tolerance_m = 0.0005;
  double damping = 1e-4;                 // Levenberg-Marquardt, m^2
  double rest_weight_m_per_rad = 0.004;  // pull toward the start angles: picks the natural of
                                         // the many thumb poses that reach a point
};

class PostureSolver {
 public:
  explicit PostureSolver(const HandModel& model, ThumbIkParams ik = {}) : model_(model), ik_(ik) {}

  // variation: draws the recording's own deviation (subject.style.repeat_sd_rad); nullptr
  // gives the subject's mean posture.
  HandPose solve(const PostureSpec& spec, const SubjectParams& subject,
                 Rng* variation = nullptr) const;

  // Forearm rotation for one recording, radians (posture's range, subject's habit; the robot's
  // wrist stops at +-45 deg).
  double wristRoll(const PostureSpec& spec, const SubjectParams& subject,
                   Rng* variation = nullptr) const;

  // The thumb angles that put its tip nearest to target (palm frame), within limits.
  FingerAngles reach(const core::Vec3& target, const FingerAngles& start,
                     const SubjectParams& subject) const;

 private:
  FingerAngles limited(int finger, FingerAngles q, const SubjectParams& subject) const;
  const HandModel& model_;
  ThumbIkParams ik_;
};

}  // namespace sign_hand::sim
