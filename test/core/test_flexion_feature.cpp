#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sign_hand/features/flexion_angle_feature.h"

using namespace sign_hand::core;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A right hand, palm facing -y, fingers along -z, thumb toward -x: the long fingers bent at
// MCP by `mcp` (about the hand's side axis), the index bent 90 degrees at its PIP, the
// pinky spread sideways by 10 degrees; the thumb out at 40 degrees in the palm plane.
HandFrame hand(double mcp = 0.3) {
  HandFrame f;
  f.valid = true;
  f.side = HandSide::kRight;
  f.palm_position = Vec3(0, 0.3, 0);
  f.palm_normal = Vec3(0, -1, 0);
  f.hand_direction = Vec3(0, 0, -1);
  const double lengths[4] = {0.06, 0.04, 0.025, 0.02};
  for (int i = 1; i < kFingerCount; ++i) {
    auto& j = f.fingers[i].joints;
    j[0] = Vec3(0.02 * (i - 2.5), 0.3, 0.02);
    Vec3 dir(0, 0, -1);
    j[1] = j[0] + dir * lengths[0];
    // Flex toward the palm (the -y side) by mcp; spread the pinky about the normal.
    const Vec3 side(1, 0, 0);
    dir = Eigen::AngleAxisd(-mcp, side) * dir;
    if (i == 4) dir = Eigen::AngleAxisd(0.1745, Vec3(0, -1, 0)) * dir;
    j[2] = j[1] + dir * lengths[1];
    if (i == 1) dir = Eigen::AngleAxisd(-kPi / 2, side) * dir;
    j[3] = j[2] + dir * lengths[2];
    j[4] = j[3] + dir * lengths[3];
    f.fingers[i].tip_position = j[4];
  }
  auto& t = f.fingers[0].joints;
  t[0] = t[1] = Vec3(-0.03, 0.3, 0.0);
  const Vec3 tdir = Eigen::AngleAxisd(0.6981, Vec3(0, -1, 0)) * Vec3(0, 0, -1);
  t[2] = t[1] + tdir * 0.04;
  t[3] = t[2] + tdir * 0.03;
  t[4] = t[3] + tdir * 0.025;
  f.fingers[0].tip_position = t[4];
  return f;
}

// The same hand scaled about the origin and moved (every position; directions unchanged).
HandFrame transformed(const HandFrame& in, double scale, const Eigen::Matrix3d& rotation,
                      const Vec3& shift) {
  HandFrame f = in;
  auto map = [&](const Vec3& p) { return Vec3(rotation * (p * scale) + shift); };
  f.palm_position = map(in.palm_position);
  f.palm_normal = rotation * in.palm_normal;
  f.hand_direction = rotation * in.hand_direction;
  for (int i = 0; i < kFingerCount; ++i) {
    f.fingers[i].tip_position = map(in.fingers[i].tip_position);
    for (int b = 0; b < kJointCount; ++b) f.fingers[i].joints[b] = map(in.fingers[i].joints[b]);
  }
  return f;
}

}  // namespace

TEST(FlexionAngleFeature, MeasuresTheJointAngles) {
  double v[FlexionAngleFeature::kDimension];
  FlexionAngleFeature().compute(hand(0.3), v);
  EXPECT_NEAR(v[4 + 0], 0.3, 1e-9);                 // index MCP
  EXPECT_NEAR(v[4 + 1], kPi / 2, 1e-9);             // index PIP
  EXPECT_NEAR(v[4 + 2], 0.0, 1e-9);                 // index DIP straight
  EXPECT_NEAR(v[4 + 3], 0.0, 1e-9);                 // index not spread
  EXPECT_NEAR(v[8 + 1], 0.0, 1e-9);                 // middle PIP straight
  EXPECT_NEAR(std::fabs(v[16 + 3]), 0.1745, 1e-3);  // pinky spread
  EXPECT_NEAR(v[0], 0.0, 1e-9);                     // thumb straight
  EXPECT_NEAR(std::fabs(v[2]), 0.6981, 1e-9);       // thumb abduction in the palm plane
  EXPECT_NEAR(v[3], 0.0, 1e-9);                     // ... and not out of it
}

TEST(FlexionAngleFeature, DoesNotChangeWithHandSizePlaceOrTurn) {
  double ref[20], other[20];
  const HandFrame base = hand();
  FlexionAngleFeature().compute(base, ref);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.7, Vec3(0.3, 1, -0.2).normalized()).toRotationMatrix();
  for (double scale : {0.7, 0.85, 1.25, 1.6}) {
    FlexionAngleFeature().compute(transformed(base, scale, turn, Vec3(0.05, -0.1, 0.2)), other);
    for (int i = 0; i < 20; ++i)
      EXPECT_NEAR(other[i], ref[i], 1e-9) << "scale " << scale << " dim " << i;
  }
  // The thesis feature, by contrast, grows with the hand.
  const auto small = ThesisDistanceFeature().compute(transformed(base, 0.7, turn, Vec3::Zero()));
  const auto large = ThesisDistanceFeature().compute(transformed(base, 1.6, turn, Vec3::Zero()));
  EXPECT_GT(large[0] - small[0], 0.05);
}

TEST(FlexionAngleFeature, MirroredLeftHandGivesTheSameValues) {
  const HandFrame right = hand();
  // Mirror x: a left hand in the same posture.
  HandFrame left = right;
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(0, 0) = -1;
  left = transformed(right, 1.0, mirror, Vec3::Zero());
  left.side = HandSide::kLeft;
  double r[20], l[20];
  FlexionAngleFeature().compute(right, r);
  FlexionAngleFeature().compute(left, l);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(l[i], r[i], 1e-9) << i;
}

TEST(FlexionAngleFeature, SelectableByNameAndMissingJointsAreNotFinite) {
  auto f = makePostureFeature("flexion_angles_20d");
  EXPECT_EQ(f->dimension(), 20);
  HandFrame empty;
  const auto v = f->compute(empty);
  bool any_nan = false;
  for (double x : v) any_nan |= !std::isfinite(x);
  EXPECT_TRUE(any_nan);
}
