#include "sign_hand/features/oriented_pose_feature.h"

#include <limits>

#include "sign_hand/features/flexion_angle_feature.h"

namespace sign_hand::core {
namespace {

Vec3 unitOrNaN(const Vec3& v) {
  const double n = v.norm();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  return n > 0.0 ? Vec3(v / n) : Vec3(kNaN, kNaN, kNaN);
}

}  // namespace

void OrientedPoseFeature::compute(const HandFrame& f, double* out) const {
  FlexionAngleFeature().compute(f, out);
  ScaledDistanceFeature().compute(f, out + FlexionAngleFeature::kDimension);
  const Vec3 n = unitOrNaN(f.palm_normal);
  // As the angles' palm frame: the direction perpendicular to the normal (the SDK reports the
  // two nearly, not exactly, perpendicular).
  const Vec3 d = unitOrNaN(f.hand_direction - n * n.dot(f.hand_direction));
  const double mirror = f.side == HandSide::kLeft ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i) {
    out[kDirectionOffset + i] = d[i];
    out[kNormalOffset + i] = n[i];
  }
  out[kDirectionOffset] *= mirror;
  out[kNormalOffset] *= mirror;
}

}  // namespace sign_hand::core
