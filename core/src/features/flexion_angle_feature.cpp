#include "sign_hand/features/flexion_angle_feature.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace sign_hand::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Vec3 unit(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3(kNaN, kNaN, kNaN);
}

// Unsigned angle between two directions, robust near 0 and pi (atan2 of |a x b| and a.b).
double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Signed angle from a to b about axis n, after projecting both onto the plane normal to n.
double signedAngleAbout(const Vec3& a, const Vec3& b, const Vec3& n) {
  const Vec3 pa = a - n * n.dot(a), pb = b - n * n.dot(b);
  return std::atan2(n.dot(pa.cross(pb)), pa.dot(pb));
}

}  // namespace

void FlexionAngleFeature::compute(const HandFrame& f, double* out) const {
  const Vec3 n = unit(f.palm_normal);
  // The palm frame: normal n, and the hand direction made orthogonal to it.
  const Vec3 d = unit(f.hand_direction - n * n.dot(f.hand_direction));
  const double mirror = f.side == HandSide::kLeft ? -1.0 : 1.0;

  const auto& t = f.fingers[static_cast<int>(FingerType::kThumb)].joints;
  const Vec3 t_prox = unit(t[kPip] - t[kMcp]);
  const Vec3 t_mid = unit(t[kDip] - t[kPip]);
  const Vec3 t_dist = unit(t[kTip] - t[kDip]);
  out[0] = angleBetween(t_prox, t_mid);
  out[1] = angleBetween(t_mid, t_dist);
  out[2] = mirror * signedAngleAbout(d, t_prox, n);
  out[3] = std::asin(std::clamp(n.dot(t_prox), -1.0, 1.0));

  for (int i = 1; i < kFingerCount; ++i) {
    const auto& j = f.fingers[i].joints;
    const Vec3 meta = unit(j[kMcp] - j[kCarpal]);
    const Vec3 prox = unit(j[kPip] - j[kMcp]);
    const Vec3 mid = unit(j[kDip] - j[kPip]);
    const Vec3 dist = unit(j[kTip] - j[kDip]);
    double* o = out + 4 * i;
    o[0] = angleBetween(meta, prox);
    o[1] = angleBetween(prox, mid);
    o[2] = angleBetween(mid, dist);
    o[3] = mirror * signedAngleAbout(meta, prox, n);
  }
}

}  // namespace sign_hand::core
