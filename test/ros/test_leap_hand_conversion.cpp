// The LeapC conversion, exercised with structs that mirror LeapC 5.x's layout and field names
// (LEAP_VECTOR, LEAP_BONE, LEAP_DIGIT, LEAP_PALM, LEAP_HAND), so it is tested without the SDK.
#include <gtest/gtest.h>

#include "../../leap_motion_node/src/leap_hand_conversion.h"

namespace {

struct FakeVector {
  float x, y, z;
};
struct FakeBone {
  FakeVector prev_joint, next_joint;
  float width;
};
struct FakeDigit {
  int finger_id;
  FakeBone bones[4];
  unsigned is_extended;
};
struct FakePalm {
  FakeVector position, stabilized_position, velocity, normal;
  float width;
  FakeVector direction;
};
struct FakeHand {
  unsigned id, flags, type;
  float confidence;
  FakePalm palm;
  FakeDigit digits[5];
};

FakeHand makeHand() {
  FakeHand h{};
  h.confidence = 0.8f;
  h.palm.position = {10.f, 200.f, -30.f};  // mm
  h.palm.velocity = {5.f, 0.f, -10.f};     // mm/s
  h.palm.normal = {0.f, -1.f, 0.f};
  h.palm.direction = {0.f, 0.f, -1.f};
  for (int d = 0; d < 5; ++d) {
    for (int b = 0; b < 4; ++b) {
      h.digits[d].bones[b].prev_joint = {20.f * d, 200.f, -30.f - 20.f * b};
      h.digits[d].bones[b].next_joint = {20.f * d, 200.f + (b == 3 ? 10.f : 0.f), -50.f - 20.f * b};
    }
    h.digits[d].is_extended = d != 2;
  }
  return h;
}

}  // namespace

TEST(LeapHandConversion, MillimetresBecomeMetres) {
  sign_hand::core::HandFrame f;
  sign_hand::convertLeapHand(makeHand(), sign_hand::core::HandSide::kRight, f);
  EXPECT_TRUE(f.valid);
  EXPECT_EQ(f.side, sign_hand::core::HandSide::kRight);
  EXPECT_NEAR(f.palm_position.x(), 0.010, 1e-9);
  EXPECT_NEAR(f.palm_position.y(), 0.200, 1e-9);
  EXPECT_NEAR(f.palm_velocity.z(), -0.010, 1e-9);
  EXPECT_NEAR(f.palm_normal.y(), -1.0, 1e-12);  // unit vectors are not scaled
  EXPECT_NEAR(f.confidence, 0.8, 1e-6);
}

TEST(LeapHandConversion, TipIsDistalNextJointAndDirectionIsDistalBone) {
  sign_hand::core::HandFrame f;
  sign_hand::convertLeapHand(makeHand(), sign_hand::core::HandSide::kLeft, f);
  const auto& index = f.fingers[1];
  EXPECT_NEAR(index.tip_position.x(), 0.020, 1e-9);
  EXPECT_NEAR(index.tip_position.y(), 0.210, 1e-9);
  EXPECT_NEAR(index.tip_position.z(), -0.110, 1e-9);
  EXPECT_NEAR(index.joints[sign_hand::core::kCarpal].z(), -0.030, 1e-9);
  EXPECT_NEAR(index.joints[sign_hand::core::kMcp].z(), -0.050, 1e-9);
  // distal bone: (0, 10, -20) mm normalised
  EXPECT_NEAR(index.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(index.direction.y(), 10.0 / std::sqrt(500.0), 1e-6);
  EXPECT_TRUE(f.fingers[1].is_extended);
  EXPECT_FALSE(f.fingers[2].is_extended);
}

TEST(LeapHandConversion, TipVelocitiesComeFromConsecutiveFrames) {
  sign_hand::core::HandFrame a, b;
  sign_hand::convertLeapHand(makeHand(), sign_hand::core::HandSide::kRight, a);
  FakeHand moved = makeHand();
  moved.digits[4].bones[3].next_joint.x += 1.0f;  // pinky tip 1 mm in +x
  sign_hand::convertLeapHand(moved, sign_hand::core::HandSide::kRight, b);
  sign_hand::differentiateTips(a, 0.01, b);
  EXPECT_NEAR(b.fingers[4].tip_velocity.x(), 0.1, 1e-6);  // 1 mm / 10 ms
  EXPECT_NEAR(b.fingers[0].tip_velocity.norm(), 0.0, 1e-12);
  sign_hand::differentiateTips(a, 0.0, b);  // first frame of a hand: no velocity yet
  EXPECT_EQ(b.fingers[4].tip_velocity.norm(), 0.0);
}
