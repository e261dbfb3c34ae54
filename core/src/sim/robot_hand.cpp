#include "sign_hand/sim/robot_hand.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

namespace sign_hand::core::sim {
namespace {

JointLimit softLimit(const urdf::Joint& j) {
  JointLimit l{j.limits->lower, j.limits->upper};
  if (j.safety) {
    l.lower = std::clamp(j.safety->soft_lower_limit, l.lower, l.upper);
    l.upper = std::clamp(j.safety->soft_upper_limit, l.lower, l.upper);
  }
  return l;
}

}  // namespace

double ActuatedJoint::angle(double c) const {
  c = std::isfinite(c) ? std::clamp(c, 0.0, 1.0) : 0.0;
  const double s = open_at_lower ? 1.0 - c : c;
  return limit.lower + s * (limit.upper - limit.lower);
}

double ActuatedJoint::command(double a) const {
  const double span = limit.upper - limit.lower;
  const double s = span > 0.0 ? (a - limit.lower) / span : 0.0;
  return open_at_lower ? 1.0 - s : s;
}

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
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw HandModelError(source + ": not a valid URDF (urdfdom could not parse it)");

  const urdf::JointConstSharedPtr roll = model->getJoint("wrist_roll");
  if (!roll || roll->type != urdf::Joint::REVOLUTE || roll->child_link_name != "palm" || !roll->limits)
    throw HandModelError(source + ": needs a revolute joint 'wrist_roll' with a <limit> whose child is 'palm'");
  if (roll->mimic) throw HandModelError(source + ": joint 'wrist_roll' must be actuated, not a <mimic>");
  hand.wrist_.name = roll->name;
  hand.wrist_.limit = {roll->limits->lower, roll->limits->upper};
  hand.wrist_.soft = softLimit(*roll);
  hand.wrist_.open_at_lower = false;

  for (int f = 0; f < kFingerCount; ++f) {
    ActuatedJoint& a = hand.fingers_[f];
    std::vector<urdf::JointConstSharedPtr> mimics;
    for (int d = 0; d < kDofCount; ++d) {
      const urdf::JointConstSharedPtr j = model->getJoint(dofJointName(f, d));
      if (j->type == urdf::Joint::FIXED) continue;  // HandModel checked: fixed or revolute
      if (j->mimic) {
        mimics.push_back(j);
        continue;
      }
      if (!a.name.empty())
        throw HandModelError(source + ": finger '" + fingerName(f) + "' has two actuated joints, '" +
                             a.name + "' and '" + j->name + "' (one tendon: the others must <mimic>)");
      a.name = j->name;
      a.dof = d;
      a.limit = {j->limits->lower, j->limits->upper};
      a.soft = softLimit(*j);
      a.open_at_lower = true;
    }
    if (a.name.empty())
      throw HandModelError(source + ": finger '" + fingerName(f) + "' has no actuated joint");
    for (const auto& j : mimics) {
      if (j->mimic->joint_name != a.name)
        throw HandModelError(source + ": joint '" + j->name + "' mimics '" + j->mimic->joint_name +
                             "', expected its finger's actuated joint '" + a.name + "'");
      MimicJoint m;
      m.name = j->name;
      for (int d = 0; d < kDofCount; ++d)
        if (dofJointName(f, d) == j->name) m.dof = d;
      m.multiplier = j->mimic->multiplier;
      m.offset = j->mimic->offset;
      m.limit = {j->limits->lower, j->limits->upper};
      a.mimics.push_back(m);
    }
  }
  return hand;
}

std::pair<double, double> RobotHand::commandRange(const ActuatedJoint& j) const {
  const double a = j.command(j.soft.lower), b = j.command(j.soft.upper);
  return {std::clamp(std::min(a, b), 0.0, 1.0), std::clamp(std::max(a, b), 0.0, 1.0)};
}

HandPose RobotHand::pose(const std::array<double, kFingerCount>& hand) const {
  HandPose pose;
  for (int f = 0; f < kFingerCount; ++f) {
    const ActuatedJoint& a = fingers_[f];
    const double q = a.angle(hand[f]);
    pose.fingers[f][a.dof] = q;
    for (const MimicJoint& m : a.mimics)
      pose.fingers[f][m.dof] = std::clamp(m.multiplier * q + m.offset, m.limit.lower, m.limit.upper);
  }
  return pose;
}

RobotJointPositions RobotHand::jointPositions(const std::array<double, kFingerCount>& hand,
                                              double wrist) const {
  RobotJointPositions out;
  out.names.push_back(wrist_.name);
  out.positions.push_back(wrist_.angle(wrist));
  const HandPose p = pose(hand);
  for (int f = 0; f < kFingerCount; ++f) {
    const ActuatedJoint& a = fingers_[f];
    out.names.push_back(a.name);
    out.positions.push_back(p.fingers[f][a.dof]);
    for (const MimicJoint& m : a.mimics) {
      out.names.push_back(m.name);
      out.positions.push_back(p.fingers[f][m.dof]);
    }
  }
  return out;
}

}  // namespace sign_hand::core::sim
