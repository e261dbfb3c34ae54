#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sign_hand/features/flexion_angle_feature.h"
#include "test_hand_frames.h"

using namespace sign_hand::core;
using test::hand;
using test::kPi;
using test::transformed;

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
