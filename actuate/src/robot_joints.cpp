#include "sign_hand/actuate/robot_joints.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

namespace sign_hand::actuate {
namespace {

const char* const kLongFingerJoints[] = {"mcp_abduction", "mcp_flexion", "pip", "dip"};
const char* const kThumbJoints[] = {"thumb_cmc_abduction", "thumb_cmc_flexion", "thumb_mcp",
                                    "thumb_ip"};

JointRange softLimit(const urdf::Joint& j) {
  JointRange l{j.limits->lower, j.limits->upper};
  if (j.safety) {
    l.lower = std::clamp(j.safety->soft_lower_limit, l.lower, l.upper);
    l.upper = std::clamp(j.safety->soft_upper_limit, l.lower, l.upper);
  }
  return l;
}

}  // namespace

std::string fingerJointName(int finger, int dof) {
  return finger == static_cast<int>(core::FingerType::kThumb)
             ? std::string(kThumbJoints[dof])
             : std::string(core::fingerName(finger)) + "_" + kLongFingerJoints[dof];
}

double MimicJoint::angle(double q) const {
  return std::clamp(multiplier * q + offset, limit.lower, limit.upper);
}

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

RobotJoints RobotJoints::load(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) throw RobotJointsError(urdf_path + ": cannot open robot hand URDF");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromXml(ss.str(), urdf_path);
}

RobotJoints RobotJoints::fromXml(const std::string& xml, const std::string& source) {
  RobotJoints hand;
  hand.source_ = source;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw RobotJointsError(source + ": not a valid URDF (urdfdom could not parse it)");

  const urdf::JointConstSharedPtr roll = model->getJoint("wrist_roll");
  if (!roll || roll->type != urdf::Joint::REVOLUTE || roll->child_link_name != "palm" ||
      !roll->limits)
    throw RobotJointsError(
        source + ": needs a revolute joint 'wrist_roll' with a <limit> whose child is 'palm'");
  if (roll->mimic)
    throw RobotJointsError(source + ": joint 'wrist_roll' must be actuated, not a <mimic>");
  hand.wrist_.name = roll->name;
  hand.wrist_.limit = {roll->limits->lower, roll->limits->upper};
  hand.wrist_.soft = softLimit(*roll);
  hand.wrist_.open_at_lower = false;

  for (int f = 0; f < core::kFingerCount; ++f) {
    ActuatedJoint& a = hand.fingers_[f];
    std::vector<urdf::JointConstSharedPtr> mimics;
    for (int d = 0; d < kFingerJointCount; ++d) {
      const std::string jn = fingerJointName(f, d);
      const urdf::JointConstSharedPtr j = model->getJoint(jn);
      if (!j) throw RobotJointsError(source + ": missing joint '" + jn + "'");
      if (j->type == urdf::Joint::FIXED) continue;
      if (j->type != urdf::Joint::REVOLUTE || !j->limits)
        throw RobotJointsError(source + ": joint '" + jn +
                               "' must be fixed, or revolute with a <limit>");
      if (j->mimic) {
        mimics.push_back(j);
        continue;
      }
      if (!a.name.empty())
        throw RobotJointsError(source + ": finger '" + core::fingerName(f) +
                               "' has two actuated joints, '" + a.name + "' and '" + j->name +
                               "' (one tendon: the others must <mimic>)");
      a.name = j->name;
      a.dof = d;
      a.limit = {j->limits->lower, j->limits->upper};
      a.soft = softLimit(*j);
      a.open_at_lower = true;
    }
    if (a.name.empty())
      throw RobotJointsError(source + ": finger '" + core::fingerName(f) +
                             "' has no actuated joint");
    for (const auto& j : mimics) {
      if (j->mimic->joint_name != a.name)
        throw RobotJointsError(source + ": joint '" + j->name + "' mimics '" +
                               j->mimic->joint_name + "', expected its finger's actuated joint '" +
                               a.name + "'");
      MimicJoint m;
      m.name = j->name;
      for (int d = 0; d < kFingerJointCount; ++d)
        if (fingerJointName(f, d) == j->name) m.dof = d;
      m.multiplier = j->mimic->multiplier;
      m.offset = j->mimic->offset;
      m.limit = {j->limits->lower, j->limits->upper};
      a.mimics.push_back(m);
    }
  }
  return hand;
}

std::pair<double, double> RobotJoints::commandRange(const ActuatedJoint& j) const {
  const double a = j.command(j.soft.lower), b = j.command(j.soft.upper);
  return {std::clamp(std::min(a, b), 0.0, 1.0), std::clamp(std::max(a, b), 0.0, 1.0)};
}

RobotJointPositions RobotJoints::jointPositions(const std::array<double, core::kFingerCount>& hand,
                                                double wrist) const {
  RobotJointPositions out;
  out.names.push_back(wrist_.name);
  out.positions.push_back(wrist_.angle(wrist));
  for (int f = 0; f < core::kFingerCount; ++f) {
    const ActuatedJoint& a = fingers_[f];
    const double q = a.angle(hand[f]);
    out.names.push_back(a.name);
    out.positions.push_back(q);
    for (const MimicJoint& m : a.mimics) {
      out.names.push_back(m.name);
      out.positions.push_back(m.angle(q));
    }
  }
  return out;
}

}  // namespace sign_hand::actuate
