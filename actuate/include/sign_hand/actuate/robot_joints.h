// The thesis' robot hand (urdf/robot_hand.urdf) as its motors drive it: per finger ONE
// actuated joint, whose tendon the finger's motor command pulls, and the phalanx joints that
// follow it through <mimic>; and the wrist roll joint. Read with urdfdom. The motor nodes
// narrow their commands into these limits; the simulator (sim/robot_hand.h) adds the hand's
// kinematics on top.
//
// Commands are the motor nodes' [0,1] (config/poses.yaml): a finger's 1 is fully open (the
// actuated joint's lower limit), 0 fully closed (its upper limit, tendon pulled); the wrist's
// 0 / 0.5 / 1 are the roll joint's lower limit / middle / upper limit (-45 / 0 / +45 deg).
// An optional <safety_controller soft_lower_limit soft_upper_limit> narrows the range the
// motors may be sent to (commandRange()); the command scale stays the <limit>'s.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/frame.h"

namespace sign_hand::actuate {

class RobotJointsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The four degrees of freedom of one finger in the hand URDFs' chain order (mcp abduction,
// mcp flexion, pip, dip; the thumb's cmc abduction, cmc flexion, mcp, ip).
constexpr int kFingerJointCount = 4;
// The URDF joint name of a finger's degree of freedom ("index_pip", "thumb_cmc_flexion"); the
// human and the robot hand URDFs share the names.
std::string fingerJointName(int finger, int dof);

struct JointRange {
  double lower = 0.0;  // rad
  double upper = 0.0;  // rad
};

struct MimicJoint {
  std::string name;
  int dof = 0;  // index in the finger's chain (fingerJointName)
  double multiplier = 1.0;
  double offset = 0.0;  // rad
  JointRange limit;
  double angle(double actuated_angle) const;  // clamped into limit
};

struct ActuatedJoint {
  std::string name;
  int dof = 0;                // index in the finger's chain (fingers); unused for the wrist
  JointRange limit;           // rad: the whole command scale
  JointRange soft;            // rad: where the motors may go (= limit without a safety_controller)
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

class RobotJoints {
 public:
  // Throws RobotJointsError naming the file and what is missing or inconsistent: a finger
  // without exactly one actuated joint, a mimic that follows another finger's joint, no wrist
  // roll.
  static RobotJoints load(const std::string& urdf_path);
  static RobotJoints fromXml(const std::string& xml, const std::string& source_name);

  const ActuatedJoint& finger(int finger) const { return fingers_[finger]; }  // thumb..pinky
  const ActuatedJoint& wrist() const { return wrist_; }
  // The [lo, hi] command interval the soft limits allow; {0, 1} without soft limits.
  std::pair<double, double> commandRange(const ActuatedJoint& joint) const;
  // Every movable joint (actuated and mimic) at five finger commands and a wrist command.
  RobotJointPositions jointPositions(const std::array<double, core::kFingerCount>& hand,
                                     double wrist) const;
  const std::string& source() const { return source_; }

 private:
  std::array<ActuatedJoint, core::kFingerCount> fingers_{};
  ActuatedJoint wrist_;
  std::string source_;
};

}  // namespace sign_hand::actuate
