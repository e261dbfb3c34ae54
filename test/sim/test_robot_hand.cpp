// The robot hand's URDF (urdf/robot_hand.urdf): one actuated joint per finger, mimic phalanges,
// the +-45 deg wrist, commands <-> angles, and the thumb's reach (digit 6, thesis 4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sign_hand/sim/robot_hand.h"
#include "test_util.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;
using sign_hand::test::replaced;

namespace {

const std::string kUrdf = std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/robot_hand.urdf";
constexpr int kThumbF = static_cast<int>(FingerType::kThumb);
constexpr int kIndexF = static_cast<int>(FingerType::kIndex);
constexpr int kRingF = static_cast<int>(FingerType::kRing);
constexpr int kPinkyF = static_cast<int>(FingerType::kPinky);

}  // namespace

TEST(RobotHand, OneActuatedJointPerFingerTheOthersMimicIt) {
  const RobotHand r = RobotHand::load(kUrdf);
  EXPECT_EQ(r.finger(kIndexF).name, "index_mcp_flexion");
  EXPECT_EQ(r.finger(kThumbF).name, "thumb_cmc_flexion");
  for (int f = 0; f < kFingerCount; ++f) EXPECT_EQ(r.finger(f).mimics.size(), 2u) << fingerName(f);
  // The printed hand is a little larger than an average adult's (0.186 m).
  EXPECT_GT(r.model().handLength(), 0.195);
  EXPECT_LT(r.model().handLength(), 0.215);
  // No abduction: the fixed joints have a zero range.
  EXPECT_EQ(r.model().limit(kIndexF, kSpread).upper, 0.0);
}

TEST(RobotHand, WristCommandSpansPlusMinus45Degrees) {
  const RobotHand r = RobotHand::load(kUrdf);
  EXPECT_NEAR(r.wristAngle(0.0), -M_PI / 4, 1e-4);
  EXPECT_NEAR(r.wristAngle(0.5), 0.0, 1e-9);
  EXPECT_NEAR(r.wristAngle(1.0), M_PI / 4, 1e-4);
  EXPECT_NEAR(r.wristAngle(7.0), M_PI / 4, 1e-4);  // clamped
}

TEST(RobotHand, FingerCommandOneIsOpenZeroIsClosedAndMimicsFollow) {
  const RobotHand r = RobotHand::load(kUrdf);
  const ActuatedJoint& index = r.finger(kIndexF);
  EXPECT_DOUBLE_EQ(index.angle(1.0), index.limit.lower);
  EXPECT_DOUBLE_EQ(index.angle(0.0), index.limit.upper);
  EXPECT_NEAR(index.command(index.angle(0.3)), 0.3, 1e-12);
  const HandPose p = r.pose({1, 0, 1, 1, 1});
  EXPECT_DOUBLE_EQ(p.fingers[kIndexF][kBase], index.limit.upper);
  for (const MimicJoint& m : index.mimics)
    EXPECT_NEAR(p.fingers[kIndexF][m.dof], m.multiplier * index.limit.upper + m.offset, 1e-12);
  EXPECT_DOUBLE_EQ(p.fingers[kRingF][kMid], 0.0);  // open
  const RobotJointPositions js = r.jointPositions({1, 0, 1, 1, 1}, 0.5);
  ASSERT_EQ(js.names.size(), 1u + 5u * 3u);  // wrist + (actuated + 2 mimics) per finger
  EXPECT_EQ(js.names[0], "wrist_roll");
}

TEST(RobotHand, ClosedThumbCannotReachTheLittleFinger) {
  // Digit 6 asks thumb and pinky to meet; with one thumb joint the tip sweeps toward the
  // curled index and middle fingers only (thesis 4.1: "failed to achieve the connection").
  const RobotHand r = RobotHand::load(kUrdf);
  const HandJoints j = r.model().forward(r.pose({0, 1, 1, 1, 0}));
  const double thumb_to_pinky = (j[kThumbF][kTip] - j[kPinkyF][kTip]).norm();
  EXPECT_GT(thumb_to_pinky, 0.05);
  const HandJoints fist = r.model().forward(r.pose({0, 0, 0, 0, 0}));
  const int middle = static_cast<int>(FingerType::kMiddle);
  EXPECT_LT((fist[kThumbF][kTip] - fist[middle][kPip]).norm(), 0.03);  // "A": over the fist
}

TEST(RobotHand, SoftLimitsNarrowTheCommandRange) {
  std::string xml =
      replaced(sign_hand::test::readAll(kUrdf),
               "<limit lower=\"-0.7854\" upper=\"0.7854\" effort=\"1.5\" velocity=\"5.2\"/>",
               "<limit lower=\"-0.7854\" upper=\"0.7854\" effort=\"1.5\" velocity=\"5.2\"/>"
               "<safety_controller soft_lower_limit=\"0\" soft_upper_limit=\"0.7854\" "
               "k_position=\"1\" k_velocity=\"1\"/>");
  const RobotHand r = RobotHand::fromXml(xml, "soft.urdf");
  const auto [lo, hi] = r.commandRange(r.wrist());
  EXPECT_NEAR(lo, 0.5, 1e-9);
  EXPECT_NEAR(hi, 1.0, 1e-9);
  const RobotHand plain = RobotHand::load(kUrdf);
  EXPECT_EQ(plain.commandRange(plain.finger(kIndexF)), (std::pair<double, double>{0.0, 1.0}));
}

TEST(RobotHand, RejectsAFingerWithTwoActuatedJoints) {
  const std::string xml =
      replaced(sign_hand::test::readAll(kUrdf),
               "<mimic joint=\"ring_mcp_flexion\" multiplier=\"1.00\" offset=\"0\"/>", "");
  try {
    RobotHand::fromXml(xml, "bad.urdf");
    FAIL() << "accepted two actuated ring joints";
  } catch (const HandModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf: finger 'ring' has two actuated joints"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(RobotHand::fromXml(replaced(sign_hand::test::readAll(kUrdf), "name=\"wrist_roll\"",
                                           "name=\"wrist_yaw\""),
                                  "w.urdf"),
               HandModelError);
}
