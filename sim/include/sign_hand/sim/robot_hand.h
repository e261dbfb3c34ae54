// The thesis' robot hand (urdf/robot_hand.urdf) as its motors drive it (the joint table is
// actuate/robot_joints.h's) and as the simulator renders it: per finger ONE
// actuated joint, whose tendon the finger's motor command pulls, and the phalanx joints that
// follow it through <mimic>; and the wrist roll joint. Read with urdfdom.
//
// Commands are the motor nodes' [0,1] (config/poses.yaml): a finger's 1 is fully open (the
// actuated joint's lower limit), 0 fully closed (its upper limit, tendon pulled); the wrist's
// 0 / 0.5 / 1 are the roll joint's lower limit / middle / upper limit (-45 / 0 / +45 deg).
// An optional <safety_controller soft_lower_limit soft_upper_limit> narrows the range the
// motors may be sent to (commandRange()); the command scale stays the <limit>'s.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/actuate/robot_joints.h"
#include "sign_hand/sim/hand_model.h"

namespace sign_hand::sim {

// The joint table is actuate's (the motor nodes read the same one); here under the simulator's
// names.
using actuate::ActuatedJoint;
using actuate::MimicJoint;
using actuate::RobotJointPositions;

class RobotHand {
 public:
  // Throws HandModelError naming the file and what is missing or inconsistent: a finger without
  // exactly one actuated joint, a mimic that follows another finger's joint, no wrist roll.
  static RobotHand load(const std::string& urdf_path);
  static RobotHand fromXml(const std::string& xml, const std::string& source_name);

  const ActuatedJoint& finger(int finger) const { return joints_.finger(finger); }  // thumb..pinky
  const ActuatedJoint& wrist() const { return joints_.wrist(); }
  // The [lo, hi] command interval the soft limits allow; {0, 1} without soft limits.
  std::pair<double, double> commandRange(const ActuatedJoint& joint) const {
    return joints_.commandRange(joint);
  }

  // Every movable joint (actuated and mimic) at five finger commands and a wrist command.
  RobotJointPositions jointPositions(const std::array<double, core::kFingerCount>& hand,
                                     double wrist) const {
    return joints_.jointPositions(hand, wrist);
  }
  // The finger angles in HandModel's layout (fixed dofs 0) for five finger commands.
  HandPose pose(const std::array<double, core::kFingerCount>& hand) const;
  double wristAngle(double command) const { return joints_.wrist().angle(command); }

  // The fingers as HandModel reads them from the same URDF (for the Leap simulator).
  const HandModel& model() const { return model_; }
  const std::string& source() const { return model_.source(); }

 private:
  actuate::RobotJoints joints_;
  HandModel model_;
};

}  // namespace sign_hand::sim
