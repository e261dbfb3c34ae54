#include "sign_hand/features/oriented_pose_feature.h"

#include <limits>

#include <Eigen/Geometry>

#include "sign_hand/features/flexion_angle_feature.h"

namespace sign_hand::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Vec3 unitOrNaN(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3(kNaN, kNaN, kNaN);
}

// The shortest rotation taking the line of sight (device -> palm) onto the device's +y: the
// one facingPlacement turns a centred hand by, undone. NaN for a palm at the origin.
Eigen::Matrix3d lineOfSightRotation(const Vec3& palm) {
  const Vec3 u = unitOrNaN(palm);
  if (!u.allFinite()) return Eigen::Matrix3d::Constant(kNaN);
  return Eigen::Quaterniond::FromTwoVectors(u, Vec3::UnitY()).toRotationMatrix();
}

}  // namespace

void OrientedPoseFeature::compute(const HandFrame& f, double* out) const {
  FlexionAngleFeature().compute(f, out);
  ScaledDistanceFeature().compute(f, out + FlexionAngleFeature::kDimension);
  Vec3 n = unitOrNaN(f.palm_normal);
  // As the angles' palm frame: the direction perpendicular to the normal (the SDK reports the
  // two nearly, not exactly, perpendicular).
  Vec3 d = unitOrNaN(f.hand_direction - n * n.dot(f.hand_direction));
  if (axes_ == Axes::kLineOfSight) {
    const Eigen::Matrix3d r = lineOfSightRotation(f.palm_position);
    n = r * n;
    d = r * d;
  }
  const double mirror = f.side == HandSide::kLeft ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i) {
    out[kDirectionOffset + i] = d[i];
    out[kNormalOffset + i] = n[i];
  }
  out[kDirectionOffset] *= mirror;
  out[kNormalOffset] *= mirror;
}

}  // namespace sign_hand::core
