// The URDF hand and its forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "sign_hand/sim/hand_model.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

const std::string kUrdf = std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf";
constexpr int kThumbF = static_cast<int>(FingerType::kThumb);
constexpr int kIndexF = static_cast<int>(FingerType::kIndex);
constexpr int kMiddleF = static_cast<int>(FingerType::kMiddle);

double phalanges(const FingerJoints& j) {
  return (j[kPip] - j[kMcp]).norm() + (j[kDip] - j[kPip]).norm() + (j[kTip] - j[kDip]).norm();
}

}  // namespace

TEST(SimHandModel, ParsesTheBundledUrdf) {
  const HandModel m = HandModel::load(kUrdf);
  EXPECT_EQ(m.source(), kUrdf);
  // Adult hand length (wrist crease to middle fingertip), thesis-era anthropometry.
  EXPECT_GT(m.handLength(), 0.18);
  EXPECT_LT(m.handLength(), 0.19);
  // Limits come from the URDF: MCP flexion reaches a fist, not backwards.
  EXPECT_GT(m.limit(kIndexF, kBase).upper, 1.4);
  EXPECT_LT(m.limit(kIndexF, kBase).lower, 0.0);
}

TEST(SimHandModel, ExtendedIndexTipIsThePhalanxSumFromTheMcp) {
  const HandModel m = HandModel::load(kUrdf);
  const FingerJoints j = m.forwardFinger(kIndexF, FingerAngles{});
  // URDF index: proximal 40.0 + middle 23.0 + distal 19.0 mm.
  EXPECT_NEAR((j[kTip] - j[kMcp]).norm(), 0.040 + 0.023 + 0.019, 1e-9);
  EXPECT_NEAR(m.chainLength(kIndexF), 0.082, 1e-9);
  // Straight along the hand direction (+x of the palm frame).
  const Vec3 dir = (j[kTip] - j[kMcp]).normalized();
  EXPECT_GT(dir.x(), 0.999);
}

TEST(SimHandModel, FlexionCurlsTowardThePalmAndKeepsBoneLengths) {
  const HandModel m = HandModel::load(kUrdf);
  const FingerJoints straight = m.forwardFinger(kMiddleF, FingerAngles{});
  const FingerJoints fist = m.forwardFinger(kMiddleF, FingerAngles{0.0, 1.4, 1.6, 1.0});
  EXPECT_NEAR(phalanges(fist), phalanges(straight), 1e-9);
  EXPECT_LT((fist[kTip] - fist[kMcp]).norm(), 0.6 * (straight[kTip] - straight[kMcp]).norm());
  EXPECT_GT(fist[kPip].z(), 0.0);  // toward the palm normal (+z)
  // Positive abduction moves the finger toward the thumb (-y).
  const FingerJoints spread = m.forwardFinger(kMiddleF, FingerAngles{0.3, 0.0, 0.0, 0.0});
  EXPECT_LT(spread[kTip].y(), straight[kTip].y() - 0.02);
}

TEST(SimHandModel, ThumbHasTheLeapsZeroLengthMetacarpal) {
  const HandModel m = HandModel::load(kUrdf);
  const FingerJoints t = m.forwardFinger(kThumbF, FingerAngles{0.2, 0.3, 0.2, 0.2});
  EXPECT_EQ(t[kCarpal], t[kMcp]);
  EXPECT_NEAR(m.chainLength(kThumbF), 0.046 + 0.032 + 0.026, 1e-9);
  // At rest the thumb sits on the radial side (-y) of the index.
  const FingerJoints rest = m.forwardFinger(kThumbF, FingerAngles{});
  EXPECT_LT(rest[kTip].y(), m.forwardFinger(kIndexF, FingerAngles{})[kMcp].y());
}

TEST(SimHandModel, ShapeScalesLengths) {
  const HandModel m = HandModel::load(kUrdf);
  HandShape small;
  small.scale = 0.8;
  EXPECT_NEAR(m.handLength(small), 0.8 * m.handLength(), 1e-9);
  HandShape long_index;
  long_index.finger_length[kIndexF] = 1.05;
  EXPECT_NEAR(m.chainLength(kIndexF, long_index), 1.05 * m.chainLength(kIndexF), 1e-9);
  EXPECT_NEAR(m.chainLength(kMiddleF, long_index), m.chainLength(kMiddleF), 1e-12);
  HandShape wide;
  wide.palm_width = 1.1;
  const double narrow_gap = (m.forwardFinger(1, {})[kMcp] - m.forwardFinger(4, {})[kMcp]).norm();
  const double wide_gap =
      (m.forwardFinger(1, {}, wide)[kMcp] - m.forwardFinger(4, {}, wide)[kMcp]).norm();
  EXPECT_GT(wide_gap, 1.05 * narrow_gap);
}

TEST(SimHandModel, ClampsToJointLimits) {
  const HandModel m = HandModel::load(kUrdf);
  const FingerAngles q = m.clamp(kIndexF, FingerAngles{2.0, -2.0, 5.0, 0.5});
  EXPECT_DOUBLE_EQ(q[kSpread], m.limit(kIndexF, kSpread).upper);
  EXPECT_DOUBLE_EQ(q[kBase], m.limit(kIndexF, kBase).lower);
  EXPECT_DOUBLE_EQ(q[kMid], m.limit(kIndexF, kMid).upper);
  EXPECT_DOUBLE_EQ(q[kEnd], 0.5);
}

TEST(SimHandModel, BadInputNamesTheFileAndTheJoint) {
  try {
    HandModel::load("/nonexistent/hand.urdf");
    FAIL() << "expected HandModelError";
  } catch (const HandModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/hand.urdf"), std::string::npos);
  }
  EXPECT_THROW(HandModel::fromXml("<robot", "broken.urdf"), HandModelError);
  const std::string no_fingers =
      "<robot name='h'><link name='palm'/><link name='wrist'/>"
      "<joint name='wrist' type='fixed'><parent link='palm'/><child link='wrist'/></joint></robot>";
  try {
    HandModel::fromXml(no_fingers, "fingerless.urdf");
    FAIL() << "expected HandModelError";
  } catch (const HandModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fingerless.urdf"), std::string::npos);
    EXPECT_NE(what.find("thumb_cmc_abduction"), std::string::npos) << what;
  }
}

TEST(SimHandModel, FindsTheBundledUrdfOrSaysWhereItLooked) {
  const char* saved = std::getenv("SIGN_HAND_URDF_DIR");
  const std::string restore = saved ? saved : "";
  ::setenv("SIGN_HAND_URDF_DIR", (std::string(SIGN_HAND_SOURCE_DIR) + "/urdf").c_str(), 1);
  EXPECT_EQ(findUrdf(), std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  try {
    findUrdf("no_such_hand.urdf");
    FAIL() << "expected HandModelError";
  } catch (const HandModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_hand.urdf"), std::string::npos);
  }
  if (saved)
    ::setenv("SIGN_HAND_URDF_DIR", restore.c_str(), 1);
  else
    ::unsetenv("SIGN_HAND_URDF_DIR");
}
