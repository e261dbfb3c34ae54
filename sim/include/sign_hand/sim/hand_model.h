// The simulated hand's kinematics: a URDF hand (urdf/human_hand.urdf) read with urdfdom, and
// forward kinematics that gives the five Leap joints of every finger in the palm frame.
//
// Palm frame (see the URDF's header comment): origin at the palm centre, +x toward the fingers,
// +y toward the little finger, +z out of the palm. Metres.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sign_hand/frame.h"

namespace sign_hand::sim {

class HandModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The four degrees of freedom of one finger, radians, in chain order.
//   long fingers: kSpread = MCP abduction (+ toward the thumb), kBase = MCP flexion,
//                 kMid = PIP flexion, kEnd = DIP flexion (+ curls toward the palm)
//   thumb:        kSpread = CMC palmar abduction (+ out of the palm plane),
//                 kBase = CMC flexion (+ across the palm), kMid = MCP, kEnd = IP
enum FingerDof : int { kSpread = 0, kBase = 1, kMid = 2, kEnd = 3 };
constexpr int kDofCount = 4;
using FingerAngles = std::array<double, kDofCount>;

struct HandPose {
  std::array<FingerAngles, core::kFingerCount> fingers{};  // thumb..pinky
};

// The five Leap joints of each finger (carpal, MCP, PIP, DIP, tip), palm frame, metres.
using FingerJoints = std::array<core::Vec3, core::kJointCount>;
using HandJoints = std::array<FingerJoints, core::kFingerCount>;

// How one subject's hand differs from the URDF's reference hand.
struct HandShape {
  double scale = 1.0;                                                   // uniform, all lengths
  std::array<double, core::kFingerCount> finger_length{1, 1, 1, 1, 1};  // extra factor per finger
  double palm_width = 1.0;  // extra factor on the palm's y offsets
};

struct JointLimit {
  double lower = 0.0;  // rad
  double upper = 0.0;  // rad
};

// The URDF, reduced to five serial chains. Immutable once loaded; share one between threads.
class HandModel {
 public:
  // Throws HandModelError naming the file and the missing/ill-formed link or joint.
  static HandModel load(const std::string& urdf_path);
  static HandModel fromXml(const std::string& xml, const std::string& source_name);

  // Joint positions of every finger for a pose and a subject's shape.
  HandJoints forward(const HandPose& pose, const HandShape& shape = {}) const;
  FingerJoints forwardFinger(int finger, const FingerAngles& q, const HandShape& shape = {}) const;

  // The wrist crease in the palm frame (scaled); hand length runs from here to the middle tip.
  core::Vec3 wrist(const HandShape& shape = {}) const;
  // Wrist crease to the extended middle fingertip, m.
  double handLength(const HandShape& shape = {}) const;
  // Sum of the three phalanx lengths of a finger (thumb: metacarpal + two phalanges), m.
  double chainLength(int finger, const HandShape& shape = {}) const;

  const JointLimit& limit(int finger, int dof) const { return chains_[finger].limits[dof]; }
  FingerAngles clamp(int finger, const FingerAngles& q) const;
  const std::string& source() const { return source_; }

 private:
  // One finger as the URDF gives it: a fixed base transform, then four revolute (or fixed,
  // limits [0, 0]) joints (origin + axis each), then the fixed tip offset.
  struct Chain {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    std::array<Eigen::Isometry3d, kDofCount> origin{};
    std::array<core::Vec3, kDofCount> axis{};
    std::array<JointLimit, kDofCount> limits{};
    core::Vec3 tip = core::Vec3::Zero();
  };
  std::array<Chain, core::kFingerCount> chains_{};
  core::Vec3 wrist_ = core::Vec3::Zero();
  std::string source_;
};

// The URDF joint name of a finger's degree of freedom ("index_pip", "thumb_cmc_flexion").
std::string dofJointName(int finger, int dof);

// Where the bundled hand URDF is: $SIGN_HAND_URDF_DIR/<file>, else <pkg>/urdf/<file> for a
// sign_hand package found on $ROS_PACKAGE_PATH. Throws HandModelError listing where it looked.
std::string findUrdf(const std::string& file_name = "human_hand.urdf");
// The same for config/<file> ($SIGN_HAND_CONFIG_DIR/<file> first), e.g. "poses.yaml".
std::string findConfigFile(const std::string& file_name);

}  // namespace sign_hand::sim
