// The thesis' robot hand (urdf/robot_hand.urdf) as its motors drive it: per finger ONE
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

#include "sign_hand/sim/hand_model.h"

namespace sign_hand::core::sim {

struct MimicJoint {
  std::string name;
  int dof = 0;  // FingerDof it is in HandModel's chain
  double multiplier = 1.0;
  double offset = 0.0;  // rad
  JointLimit limit;
};

struct ActuatedJoint {
  std::string name;
  int dof = 0;             // FingerDof (fingers); unused for the wrist
  JointLimit limit;        // rad: the whole command scale
  JointLimit soft;         // rad: where the motors may go (= limit without a safety_controller)
  bool open_at_lower = true;  // fingers: command 1 -> lower; wrist: command 1 -> upper
  std::vector<MimicJoint> mimics;
  // Command in [0,1] (clamped) -> angle, and back (not clamped).
  double angle(double command) const;
  double command(double angle) const;
};

// Joint names and positions (rad), as a sensor_msgs/JointState carries them.
struct RobotJointPositions {
  std::vector<std::string> names;
  std::vector<double> positions;
};

class RobotHand {
 public:
  // Throws HandModelError naming the file and what is missing or inconsistent: a finger without
  // exactly one actuated joint, a mimic that follows another finger's joint, no wrist roll.
  static RobotHand load(const std::string& urdf_path);
  static RobotHand fromXml(const std::string& xml, const std::string& source_name);

  const ActuatedJoint& finger(int finger) const { return fingers_[finger]; }  // thumb..pinky
  const ActuatedJoint& wrist() const { return wrist_; }
  // The [lo, hi] command interval the soft limits allow; {0, 1} without soft limits.
  std::pair<double, double> commandRange(const ActuatedJoint& joint) const;

  // Every movable joint (actuated and mimic) at five finger commands and a wrist command.
  RobotJointPositions jointPositions(const std::array<double, kFingerCount>& hand,
                                     double wrist) const;
  // The finger angles in HandModel's layout (fixed dofs 0) for five finger commands.
  HandPose pose(const std::array<double, kFingerCount>& hand) const;
  double wristAngle(double command) const { return wrist_.angle(command); }

  // The fingers as HandModel reads them from the same URDF (for the Leap simulator).
  const HandModel& model() const { return model_; }
  const std::string& source() const { return model_.source(); }

 private:
  std::array<ActuatedJoint, kFingerCount> fingers_{};
  ActuatedJoint wrist_;
  HandModel model_;
};

}  // namespace sign_hand::core::sim
