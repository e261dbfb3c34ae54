#include "sign_hand/sim/hand_model.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "sign_hand/actuate/robot_joints.h"

namespace sign_hand::sim {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = core::Vec3(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d scaled(Eigen::Isometry3d t, const core::Vec3& factors) {
  t.translation() = t.translation().cwiseProduct(factors);
  return t;
}

Eigen::Isometry3d rotation(const core::Vec3& axis, double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis));
}

class ChainReader {
 public:
  ChainReader(const urdf::ModelInterface& model, const std::string& source)
      : model_(model), source_(source) {}

  urdf::JointConstSharedPtr joint(const std::string& name, int type) const {
    urdf::JointConstSharedPtr j = model_.getJoint(name);
    if (!j) throw HandModelError(source_ + ": joint '" + name + "' missing");
    if (j->type != type) {
      const bool want_revolute = type == urdf::Joint::REVOLUTE;
      throw HandModelError(source_ + ": joint '" + name + "' must be " +
                           (want_revolute ? "revolute" : "fixed"));
    }
    return j;
  }

  // Each joint must hang off the previous joint's child, so the chain really is serial.
  void expectParent(const urdf::JointConstSharedPtr& j, const std::string& parent) const {
    if (j->parent_link_name != parent)
      throw HandModelError(source_ + ": joint '" + j->name + "' has parent link '" +
                           j->parent_link_name + "', expected '" + parent + "'");
  }

 private:
  const urdf::ModelInterface& model_;
  const std::string& source_;
};

}  // namespace

HandModel HandModel::load(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) throw HandModelError(urdf_path + ": cannot open hand URDF");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromXml(ss.str(), urdf_path);
}

HandModel HandModel::fromXml(const std::string& xml, const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw HandModelError(source_name + ": not a valid URDF (urdfdom could not parse it)");
  if (!model->getLink("palm")) throw HandModelError(source_name + ": link 'palm' missing");

  HandModel hand;
  hand.source_ = source_name;
  ChainReader reader(*model, source_name);
  {
    auto w = reader.joint("wrist", urdf::Joint::FIXED);
    reader.expectParent(w, "palm");
    hand.wrist_ = toIsometry(w->parent_to_joint_origin_transform).translation();
  }
  for (int f = 0; f < core::kFingerCount; ++f) {
    Chain& c = hand.chains_[f];
    const std::string name = core::fingerName(f);
    std::string parent = "palm";
    if (f != static_cast<int>(core::FingerType::kThumb)) {
      auto carpal = reader.joint(name + "_carpal", urdf::Joint::FIXED);
      reader.expectParent(carpal, parent);
      c.base = toIsometry(carpal->parent_to_joint_origin_transform);
      parent = carpal->child_link_name;
    }
    for (int d = 0; d < kDofCount; ++d) {
      const std::string jn = dofJointName(f, d);
      // A hand that lacks a degree of freedom (the robot hand's finger abduction and thumb
      // opposition) has a fixed joint there: it keeps its origin and its angle stays 0.
      urdf::JointConstSharedPtr j = model->getJoint(jn);
      const bool fixed = j && j->type == urdf::Joint::FIXED;
      if (!fixed) j = reader.joint(jn, urdf::Joint::REVOLUTE);
      reader.expectParent(j, parent);
      c.origin[d] = toIsometry(j->parent_to_joint_origin_transform);
      parent = j->child_link_name;
      if (fixed) {
        c.axis[d] = core::Vec3::UnitZ();
        c.limits[d] = {0.0, 0.0};
        continue;
      }
      if (!j->limits) throw HandModelError(source_name + ": joint '" + jn + "' has no <limit>");
      core::Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
      if (axis.norm() < 1e-9)
        throw HandModelError(source_name + ": joint '" + jn + "' has a zero axis");
      c.axis[d] = axis.normalized();
      c.limits[d] = {j->limits->lower, j->limits->upper};
    }
    auto tip = reader.joint(name + "_tip", urdf::Joint::FIXED);
    reader.expectParent(tip, parent);
    c.tip = toIsometry(tip->parent_to_joint_origin_transform).translation();
  }
  return hand;
}

FingerJoints HandModel::forwardFinger(int finger, const FingerAngles& q,
                                      const HandShape& shape) const {
  const Chain& c = chains_[finger];
  const double s = shape.scale;
  const double sf = s * shape.finger_length[finger];
  // Offsets in the palm frame stretch with palm width; the metacarpal (long fingers' first
  // origin) is palm, not finger, so only the phalanges take the per-finger factor.
  const core::Vec3 palm_scale(s, s * shape.palm_width, s);
  const bool thumb = finger == static_cast<int>(core::FingerType::kThumb);

  FingerJoints out;
  Eigen::Isometry3d t = scaled(c.base, palm_scale);
  out[core::kCarpal] = t.translation();
  std::array<core::Vec3, kDofCount> at{};
  for (int d = 0; d < kDofCount; ++d) {
    core::Vec3 factor = core::Vec3::Constant(sf);
    if (d == 0) factor = thumb ? palm_scale : core::Vec3::Constant(s);
    t = t * scaled(c.origin[d], factor);
    at[d] = t.translation();
    t = t * rotation(c.axis[d], q[d]);
  }
  const core::Vec3 tip = t * (c.tip * sf);
  if (thumb) out[core::kCarpal] = at[0];  // zero-length metacarpal, as the Leap SDK reports it
  out[core::kMcp] = at[0];
  out[core::kPip] = at[2];
  out[core::kDip] = at[3];
  out[core::kTip] = tip;
  return out;
}

HandJoints HandModel::forward(const HandPose& pose, const HandShape& shape) const {
  HandJoints out;
  for (int f = 0; f < core::kFingerCount; ++f) out[f] = forwardFinger(f, pose.fingers[f], shape);
  return out;
}

core::Vec3 HandModel::wrist(const HandShape& shape) const {
  return wrist_.cwiseProduct(core::Vec3(shape.scale, shape.scale * shape.palm_width, shape.scale));
}

double HandModel::handLength(const HandShape& shape) const {
  const int middle = static_cast<int>(core::FingerType::kMiddle);
  return (forwardFinger(middle, FingerAngles{}, shape)[core::kTip] - wrist(shape)).norm();
}

double HandModel::chainLength(int finger, const HandShape& shape) const {
  const FingerJoints j = forwardFinger(finger, FingerAngles{}, shape);
  return (j[core::kPip] - j[core::kMcp]).norm() + (j[core::kDip] - j[core::kPip]).norm() +
         (j[core::kTip] - j[core::kDip]).norm();
}

FingerAngles HandModel::clamp(int finger, const FingerAngles& q) const {
  FingerAngles out = q;
  for (int d = 0; d < kDofCount; ++d)
    out[d] = std::clamp(q[d], chains_[finger].limits[d].lower, chains_[finger].limits[d].upper);
  return out;
}

static_assert(kDofCount == actuate::kFingerJointCount, "the URDFs' finger chains");

std::string dofJointName(int finger, int dof) { return actuate::fingerJointName(finger, dof); }

namespace {

// $<env_dir>/<file>, else <pkg>/<sub_dir>/<file> for a sign_hand package on $ROS_PACKAGE_PATH.
std::string findPackageFile(const std::string& file_name, const char* env_dir, const char* sub_dir,
                            const char* what) {
  std::vector<std::string> tried;
  auto exists = [](const std::string& p) { return std::ifstream(p).good(); };
  if (const char* dir = std::getenv(env_dir)) {
    const std::string p = std::string(dir) + "/" + file_name;
    if (exists(p)) return p;
    tried.push_back(p);
  }
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream ss(rpp);
    std::string entry;
    while (std::getline(ss, entry, ':')) {
      if (entry.empty()) continue;
      // An entry is either the package itself or a folder of packages (a workspace's src/).
      for (const std::string& pkg : {entry, entry + "/sign_hand"}) {
        if (!exists(pkg + "/package.xml")) continue;
        std::ifstream manifest(pkg + "/package.xml");
        std::stringstream m;
        m << manifest.rdbuf();
        if (m.str().find("<name>sign_hand</name>") == std::string::npos) continue;
        const std::string p = pkg + "/" + sub_dir + "/" + file_name;
        if (exists(p)) return p;
        tried.push_back(p);
      }
    }
  }
  std::string where;
  for (const auto& t : tried) where += " " + t;
  throw HandModelError(std::string(what) + " '" + file_name + "' not found (set " + env_dir +
                       " or source the workspace's setup.bash; tried:" +
                       (where.empty() ? std::string(" nothing") : where) + ")");
}

}  // namespace

std::string findUrdf(const std::string& file_name) {
  return findPackageFile(file_name, "SIGN_HAND_URDF_DIR", "urdf", "hand URDF");
}

std::string findConfigFile(const std::string& file_name) {
  return findPackageFile(file_name, "SIGN_HAND_CONFIG_DIR", "config", "config file");
}

}  // namespace sign_hand::sim
