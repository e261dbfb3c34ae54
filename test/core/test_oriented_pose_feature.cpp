#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sign_hand/features/flexion_angle_feature.h"
#include "sign_hand/features/oriented_pose_feature.h"
#include "test_hand_frames.h"

using namespace sign_hand::core;
using test::hand;
using test::kPi;
using test::transformed;

namespace {

constexpr int kDim = OrientedPoseFeature::kDimension;
constexpr int kShape = OrientedPoseFeature::kDirectionOffset;  // angles + scaled distances

std::vector<double> feature(const HandFrame& f) { return OrientedPoseFeature().compute(f); }

double maxDifference(const std::vector<double>& a, const std::vector<double>& b, int from, int to) {
  double m = 0.0;
  for (int i = from; i < to; ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST(OrientedPoseFeature, IsTheAnglesTheScaledDistancesAndTheTwoDirections) {
  const HandFrame f = hand(0.3);
  const auto v = feature(f);
  ASSERT_EQ(static_cast<int>(v.size()), kDim);
  const auto angles = FlexionAngleFeature().compute(f);
  const auto distances = ScaledDistanceFeature().compute(f);
  for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(v[i], angles[i]) << i;
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(v[20 + i], distances[i]) << i;
  // The hand points -z (away from the user), the palm faces the device (-y).
  EXPECT_NEAR(v[OrientedPoseFeature::kDirectionOffset + 2], -1.0, 1e-12);
  EXPECT_NEAR(v[OrientedPoseFeature::kNormalOffset + 1], -1.0, 1e-12);
}

// Index up vs. index toward the camera: the whole hand turned 90 degrees about the device's x
// axis. In the palm's frame nothing changed, so every distance and angle is the same, and only
// the directions tell the two postures apart.
TEST(OrientedPoseFeature, SeparatesPosturesThatDifferOnlyInWhereTheHandPoints) {
  const HandFrame up = hand(0.3);
  const Eigen::Matrix3d tip_down = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
  const HandFrame toward_camera = transformed(up, 1.0, tip_down, Vec3::Zero());
  ASSERT_NEAR(toward_camera.hand_direction.y(), -1.0, 1e-12);  // now pointing at the device

  const auto a = feature(up), b = feature(toward_camera);
  EXPECT_LT(maxDifference(a, b, 0, kShape), 1e-9) << "the handshape part must not change";
  // The 9-D and 20-D features cannot see the difference ...
  const auto ta = ThesisDistanceFeature().compute(up);
  const auto tb = ThesisDistanceFeature().compute(toward_camera);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(ta[i], tb[i], 1e-12) << i;
  // ... the directions differ by the whole turn: 90 degrees between unit vectors is a
  // component change of 1.
  EXPECT_NEAR(maxDifference(a, b, kShape, kDim), 1.0, 1e-9);
  EXPECT_NEAR(b[OrientedPoseFeature::kDirectionOffset + 1], -1.0, 1e-12);
  EXPECT_NEAR(b[OrientedPoseFeature::kNormalOffset + 2], 1.0, 1e-12);  // palm toward the user
}

TEST(OrientedPoseFeature, DoesNotChangeWhereTheHandIsOrWithItsSize) {
  const HandFrame base = hand(0.4);
  const auto ref = feature(base);
  for (const Vec3& shift : {Vec3(0.15, 0.0, 0.0), Vec3(-0.1, 0.2, 0.05), Vec3(0.0, -0.1, 0.3)}) {
    const auto moved = feature(transformed(base, 1.0, Eigen::Matrix3d::Identity(), shift));
    EXPECT_LT(maxDifference(ref, moved, 0, kDim), 1e-9) << shift.transpose();
  }
  for (double scale : {0.7, 0.85, 1.25, 1.6}) {  // a child's hand and a large adult's
    const auto scaled =
        feature(transformed(base, scale, Eigen::Matrix3d::Identity(), Vec3::Zero()));
    EXPECT_LT(maxDifference(ref, scaled, 0, kDim), 1e-9) << "scale " << scale;
  }
}

TEST(OrientedPoseFeature, MirroredLeftHandGivesTheSameValues) {
  const HandFrame right = transformed(
      hand(), 1.0, Eigen::AngleAxisd(0.6, Vec3(0.2, 1, 0.4).normalized()).toRotationMatrix(),
      Vec3::Zero());
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(0, 0) = -1;
  HandFrame left = transformed(right, 1.0, mirror, Vec3::Zero());
  left.side = HandSide::kLeft;
  EXPECT_LT(maxDifference(feature(right), feature(left), 0, kDim), 1e-9);
}

TEST(OrientedPoseFeature, SelectableByNameAndMissingDirectionsAreNotFinite) {
  auto f = makePostureFeature("oriented_pose_35d");
  EXPECT_EQ(f->dimension(), kDim);
  HandFrame no_normal = hand();
  no_normal.palm_normal = Vec3::Zero();
  const auto v = f->compute(no_normal);
  EXPECT_FALSE(std::isfinite(v[OrientedPoseFeature::kNormalOffset]));
  EXPECT_FALSE(std::isfinite(v[OrientedPoseFeature::kDirectionOffset]));
}

// --- sightline_pose_35d: the directions in the axes of the line of sight --------------------

namespace {

std::vector<double> sightline(const HandFrame& f) {
  return OrientedPoseFeature(OrientedPoseFeature::Axes::kLineOfSight).compute(f);
}

// The thesis' positions (4.1.2): 45 degrees off the device's axis, toward the user's left,
// right, up (-z, away from the user) and down (+z).
const std::vector<Vec3>& offAxis() {
  static const double s = std::sqrt(0.5);
  static const std::vector<Vec3> kDirs = {Vec3(-s, s, 0), Vec3(s, s, 0), Vec3(0, s, -s),
                                          Vec3(0, s, s), Vec3(0.3, 0.9, 0.3).normalized()};
  return kDirs;
}

// The hand carried about the device origin from straight above it to `dir`, still facing the
// device: what thesis 4.1.2 asks of a signer ("the normal of the hand's palm always direct to
// the camera") and what the simulator's facingPlacement does.
HandFrame facingFrom(const HandFrame& centred, const Vec3& dir) {
  const Eigen::Matrix3d r =
      Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), dir).toRotationMatrix();
  return transformed(centred, 1.0, r, Vec3::Zero());
}

}  // namespace

TEST(SightlinePoseFeature, AHandFacingTheDeviceGivesTheSameValuesAtEveryPosition) {
  const HandFrame centre = hand(0.3);
  const auto ref = sightline(centre);
  // Straight above the device the line of sight is the device's y: both features agree.
  EXPECT_LT(maxDifference(ref, feature(centre), 0, kDim), 1e-12);
  for (const Vec3& dir : offAxis()) {
    const HandFrame off = facingFrom(centre, dir);
    const auto s = sightline(off);
    EXPECT_LT(maxDifference(ref, s, 0, kDim), 1e-9) << dir.transpose();
    // In the device's axes the same hand moved by the whole 45 degrees: 1 - cos 45 deg at
    // least in one component of a unit vector.
    EXPECT_GT(maxDifference(ref, feature(off), kShape, kDim), 0.29) << dir.transpose();
  }
}

TEST(SightlinePoseFeature, StillSeparatesIndexUpFromIndexTowardTheCameraOffTheAxis) {
  const HandFrame up = hand(0.3);
  const Eigen::Matrix3d tip_down = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
  // The hand turned to point at the device about its own palm centre.
  HandFrame toward = transformed(up, 1.0, tip_down, Vec3::Zero());
  toward = transformed(toward, 1.0, Eigen::Matrix3d::Identity(),
                       up.palm_position - toward.palm_position);
  ASSERT_LT((toward.palm_position - up.palm_position).norm(), 1e-12);
  for (const Vec3& dir : offAxis()) {
    const auto a = sightline(facingFrom(up, dir)), b = sightline(facingFrom(toward, dir));
    EXPECT_LT(maxDifference(a, b, 0, kShape), 1e-9) << "the handshape part must not change";
    EXPECT_NEAR(maxDifference(a, b, kShape, kDim), 1.0, 1e-9) << dir.transpose();
    // "Toward the camera" is along the line of sight wherever the hand is.
    EXPECT_NEAR(b[OrientedPoseFeature::kDirectionOffset + 1], -1.0, 1e-9) << dir.transpose();
  }
}

TEST(SightlinePoseFeature, IndependentOfHandSizeAndMirroredForTheLeftHand) {
  const HandFrame right = facingFrom(
      transformed(hand(0.4), 1.0,
                  Eigen::AngleAxisd(0.4, Vec3(0.2, 1, 0.4).normalized()).toRotationMatrix(),
                  Vec3::Zero()),
      offAxis()[0]);
  const auto ref = sightline(right);
  // A child's hand and a large adult's: scaled about the device origin, the palm stays on the
  // same line of sight.
  for (double scale : {0.7, 1.3})
    EXPECT_LT(
        maxDifference(
            ref, sightline(transformed(right, scale, Eigen::Matrix3d::Identity(), Vec3::Zero())), 0,
            kDim),
        1e-9)
        << scale;
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(0, 0) = -1;
  HandFrame left = transformed(right, 1.0, mirror, Vec3::Zero());  // now at the right position
  left.side = HandSide::kLeft;
  EXPECT_LT(maxDifference(ref, sightline(left), 0, kDim), 1e-9);
}

TEST(SightlinePoseFeature, SelectableByNameAndAPalmAtTheOriginIsNotFinite) {
  auto f = makePostureFeature("sightline_pose_35d");
  EXPECT_EQ(f->name(), "sightline_pose_35d");
  EXPECT_EQ(f->dimension(), kDim);
  HandFrame at_origin = hand();
  at_origin.palm_position = Vec3::Zero();
  const auto v = f->compute(at_origin);
  EXPECT_FALSE(std::isfinite(v[OrientedPoseFeature::kDirectionOffset]));
  EXPECT_FALSE(std::isfinite(v[OrientedPoseFeature::kNormalOffset + 1]));
  EXPECT_TRUE(std::isfinite(v[0]));  // the handshape part does not need the line of sight
}
