// The servo board model: the reference behaviour the firmware must match.
#include <gtest/gtest.h>

#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/servo_board.h"

using namespace sign_hand::actuate;

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Exchange {
  std::vector<Reply> replies;
  std::vector<BoardCommand> accepted;
};

Exchange send(ServoBoard& board, const Bytes& bytes) {
  Exchange ex;
  const Bytes reply = board.receive(bytes.data(), bytes.size(), &ex.accepted);
  FrameDecoder d;
  for (const DecodeEvent& e : d.feed(reply)) {
    Reply r;
    EXPECT_EQ(e.kind, DecodeEvent::Kind::kFrame);
    if (parseReply(e.frame, r)) ex.replies.push_back(r);
  }
  return ex;
}

Exchange send(ServoBoard& board, const Frame& frame) { return send(board, encodeFrame(frame)); }

}  // namespace

TEST(ServoBoard, BootsDisabledAndRefusesTargetsUntilEnabled) {
  ServoBoard board(JointGroup::kHand);
  EXPECT_FALSE(board.enabled());
  Exchange ex = send(board, makeSetTargets(1, JointGroup::kHand, {0, 1, 0, 0, 0}));
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_FALSE(ex.replies[0].ack);
  EXPECT_EQ(ex.replies[0].seq, 1);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kDisabled));
  EXPECT_EQ(board.targets(), std::vector<double>(5, 1.0));  // still at rest

  ex = send(board, makeEnable(2, true));
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_TRUE(ex.replies[0].ack);
  EXPECT_EQ(ex.replies[0].status, kFlagEnabled);
  ex = send(board, makeSetTargets(3, JointGroup::kHand, {0, 1, 0, 0, 0}));
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_TRUE(ex.replies[0].ack);
  EXPECT_EQ(ex.replies[0].seq, 3);
  ASSERT_EQ(ex.accepted.size(), 1u);
  EXPECT_EQ(ex.accepted[0].targets, (std::vector<double>{0, 1, 0, 0, 0}));
  EXPECT_EQ(board.targets(), (std::vector<double>{0, 1, 0, 0, 0}));
  EXPECT_EQ(describeCommand(JointGroup::kHand, ex.accepted[0]),
            "seq 3 fingers 0.00 1.00 0.00 0.00 0.00");
}

TEST(ServoBoard, NacksEachKindOfBadFrame) {
  ServoBoard board(JointGroup::kWrist);
  send(board, makeEnable(0, true));

  Bytes corrupt = encodeFrame(makeSetTargets(1, JointGroup::kWrist, {0.5}));
  corrupt[5] ^= 0x01;
  Exchange ex = send(board, corrupt);
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kBadCrc));

  ex = send(board, makeSetTargets(2, JointGroup::kHand, {0, 0, 0, 0, 0}));  // hand msg to wrist
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kUnknownType));

  ex = send(board, Frame{3, static_cast<std::uint8_t>(MessageType::kSetWrist), {0x10}});
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kBadLength));

  ex = send(board, Frame{4, static_cast<std::uint8_t>(MessageType::kSetWrist), {0xFF, 0xFF}});
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kBadValue));

  ex = send(board, Frame{5, static_cast<std::uint8_t>(MessageType::kEnable), {7}});
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kBadValue));

  EXPECT_DOUBLE_EQ(board.targets()[0], 0.5);  // nothing bad was applied
  const ServoBoardStats s = board.stats();
  EXPECT_EQ(s.bad_crc, 1u);
  EXPECT_EQ(s.unknown_type, 1u);
  EXPECT_EQ(s.bad_length, 1u);
  EXPECT_EQ(s.bad_value, 2u);
  EXPECT_EQ(s.nacked, 5u);
  EXPECT_EQ(s.accepted, 1u);
}

TEST(ServoBoard, PingIsAcknowledgedWithTheTorqueFlag) {
  ServoBoard board(JointGroup::kWrist);
  Exchange ex = send(board, makePing(8));
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_TRUE(ex.replies[0].ack);
  EXPECT_EQ(ex.replies[0].status & kFlagEnabled, 0);
}

TEST(ServoBoard, DroppedFramesGetNoReply) {
  ServoBoard board(JointGroup::kWrist);
  board.dropNextFrames(2);
  EXPECT_TRUE(send(board, makePing(1)).replies.empty());
  EXPECT_TRUE(send(board, makePing(2)).replies.empty());
  EXPECT_EQ(send(board, makePing(3)).replies.size(), 1u);
  EXPECT_EQ(board.stats().dropped, 2u);
}

TEST(ServoBoard, InjectedNacksRefuseWithTheGivenError) {
  ServoBoard board(JointGroup::kWrist);
  board.nackNextFrames(1, NackError::kBadCrc);
  Exchange ex = send(board, makePing(1));
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_FALSE(ex.replies[0].ack);
  EXPECT_EQ(ex.replies[0].seq, 1);
  EXPECT_EQ(ex.replies[0].status, static_cast<std::uint8_t>(NackError::kBadCrc));
  ex = send(board, makePing(2));
  ASSERT_EQ(ex.replies.size(), 1u);
  EXPECT_TRUE(ex.replies[0].ack);
  EXPECT_EQ(board.stats().injected, 1u);
}

TEST(ServoBoard, ResetReturnsToPowerOnState) {
  ServoBoard board(JointGroup::kWrist);
  send(board, makeEnable(0, true));
  send(board, makeSetTargets(1, JointGroup::kWrist, {1.0}));
  board.reset();
  EXPECT_FALSE(board.enabled());
  EXPECT_DOUBLE_EQ(board.targets()[0], 0.5);
}
