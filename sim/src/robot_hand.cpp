#include "sign_hand/sim/robot_hand.h"

#include <fstream>
#include <sstream>

namespace sign_hand::sim {

RobotHand RobotHand::load(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) throw HandModelError(urdf_path + ": cannot open robot hand URDF");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromXml(ss.str(), urdf_path);
}

RobotHand RobotHand::fromXml(const std::string& xml, const std::string& source) {
  RobotHand hand;
  hand.model_ = HandModel::fromXml(xml, source);  // the chains' shape and names
  try {
    hand.joints_ = actuate::RobotJoints::fromXml(xml, source);
  } catch (const actuate::RobotJointsError& e) {
    throw HandModelError(e.what());
  }
  return hand;
}

HandPose RobotHand::pose(const std::array<double, core::kFingerCount>& hand) const {
  HandPose pose;
  for (int f = 0; f < core::kFingerCount; ++f) {
    const ActuatedJoint& a = joints_.finger(f);
    const double q = a.angle(hand[f]);
    pose.fingers[f][a.dof] = q;
    for (const MimicJoint& m : a.mimics) pose.fingers[f][m.dof] = m.angle(q);
  }
  return pose;
}

}  // namespace sign_hand::sim
