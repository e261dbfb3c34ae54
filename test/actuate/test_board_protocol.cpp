// The portable protocol core (board_protocol.h) on the host: pulse mapping, slew limit, the
// calibration and status payloads, and the board's link timeout and calibration handling. The
// firmware runs this same code; firmware/sim/test_firmware_sim.cpp checks it on the chip.
#include "sign_hand/actuate/board_protocol.h"

#include <gtest/gtest.h>

#include <vector>

#include "sign_hand/actuate/frame_decoder.h"
#include "sign_hand/actuate/serial_protocol.h"
#include "sign_hand/actuate/servo_board.h"

namespace {

using namespace sign_hand::actuate;

TEST(BoardProtocol, PulseTicksFollowTheCalibration) {
  ChannelCalibration cal;  // 1000..2000 us
  EXPECT_EQ(pulseTicks(cal, 0, 2), 2000);
  EXPECT_EQ(pulseTicks(cal, 10000, 2), 4000);
  EXPECT_EQ(pulseTicks(cal, 4500, 2), 2900);  // 1450 us
  EXPECT_EQ(pulseTicks(cal, 12000, 2), 4000) << "clamped";
  cal.min_us = 1100;
  cal.max_us = 1900;
  cal.flags = kCalInverted;
  EXPECT_EQ(pulseTicks(cal, 0, 2), 3800);
  EXPECT_EQ(pulseTicks(cal, 2500, 2), 3400);  // 1700 us
}

TEST(BoardProtocol, SlewLimitStepsPerFrame) {
  BoardSettings s;  // 2000 us/s = 40 us = 80 ticks per 20 ms frame
  ServoOutput out(1, 2);
  std::uint16_t wire[kMaxChannels] = {10000};
  out.jumpTo(s, wire);
  EXPECT_EQ(out.ticks(0), 4000);
  wire[0] = 0;
  int frames = 0;
  while (!out.step(s, wire)) {
    ++frames;
    ASSERT_LT(frames, 100);
  }
  EXPECT_EQ(frames + 1, 25);  // 2000 ticks / 80
  EXPECT_EQ(out.ticks(0), 2000);
  s.channels[0].slew_us_per_s = 0;  // unlimited
  wire[0] = 10000;
  EXPECT_TRUE(out.step(s, wire));
  EXPECT_EQ(out.ticks(0), 4000);
}

TEST(BoardProtocol, CalibrationAndStatusPayloadsRoundTrip) {
  ChannelCalibration cal;
  cal.min_us = 900;
  cal.max_us = 2100;
  cal.flags = kCalInverted;
  cal.slew_us_per_s = 1234;
  const Frame f = makeSetCalibration(3, 4, cal);
  EXPECT_EQ(f.payload.size(), kCalibrationPayload);
  EXPECT_EQ(static_cast<int>(f.payload.size()), expectedPayloadSize(f.type));
  std::uint8_t channel = 0;
  ChannelCalibration back;
  ASSERT_TRUE(parseCalibration(f.payload.data(), static_cast<std::uint8_t>(f.payload.size()),
                               channel, back));
  EXPECT_EQ(channel, 4);
  EXPECT_EQ(back.min_us, 900);
  EXPECT_EQ(back.max_us, 2100);
  EXPECT_EQ(back.flags, kCalInverted);
  EXPECT_EQ(back.slew_us_per_s, 1234);
  cal.max_us = 2600;
  EXPECT_FALSE(validCalibration(cal));

  StatusReport s;
  s.seq = 9;
  s.flags = kFlagEnabled | kFlagLinkLost;
  s.link_timeout_ms = 1500;
  s.garbage_bytes = 77;
  s.channels = 5;
  s.pulse_qus[4] = 6000;
  std::uint8_t payload[kMaxPayload];
  const std::size_t n = writeStatus(s, payload);
  EXPECT_EQ(n, kStatusFixedSize + 10);
  StatusReport r;
  ASSERT_TRUE(parseStatus(payload, static_cast<std::uint8_t>(n), r));
  EXPECT_EQ(r.seq, 9);
  EXPECT_EQ(r.flags, s.flags);
  EXPECT_EQ(r.link_timeout_ms, 1500);
  EXPECT_EQ(r.garbage_bytes, 77);
  EXPECT_EQ(r.pulse_qus[4], 6000);
  EXPECT_FALSE(parseStatus(payload, static_cast<std::uint8_t>(n - 1), r));
}

std::vector<Reply> replies(const std::vector<std::uint8_t>& bytes) {
  FrameDecoder d;
  std::vector<Reply> out;
  for (const DecodeEvent& e : d.feed(bytes)) {
    Reply r;
    if (e.kind == DecodeEvent::Kind::kFrame && parseReply(e.frame, r)) out.push_back(r);
  }
  return out;
}

TEST(BoardProtocol, LinkTimeoutRestsAndCutsTorqueUntilEnabled) {
  ServoBoard board(JointGroup::kWrist);
  auto send = [&](const Frame& f, std::uint32_t now) {
    const std::vector<std::uint8_t> bytes = encodeFrame(f);
    return replies(board.receive(bytes.data(), bytes.size(), nullptr, now));
  };
  EXPECT_TRUE(send(makeSetLinkTimeout(0, 400), 0).at(0).ack);
  EXPECT_TRUE(send(makeEnable(1, true), 10).at(0).ack);
  EXPECT_TRUE(send(makeSetTargets(2, JointGroup::kWrist, {1.0}), 20).at(0).ack);
  board.tick(400);  // 380 ms after the last frame
  EXPECT_TRUE(board.enabled());
  board.tick(421);
  EXPECT_FALSE(board.enabled());
  EXPECT_DOUBLE_EQ(board.targets()[0], 0.5) << "rest";
  const Reply ping = send(makePing(3), 500).at(0);
  EXPECT_TRUE(ping.ack);
  EXPECT_EQ(ping.status, kFlagLinkLost);
  EXPECT_EQ(send(makeEnable(4, true), 510).at(0).status, kFlagEnabled);
}

TEST(BoardProtocol, CalibrationIsRefusedOutOfRangeAndKeptAcrossReset) {
  ServoBoard board(JointGroup::kHand);
  ChannelCalibration cal;
  cal.min_us = 1200;
  auto send = [&](const Frame& f) {
    const std::vector<std::uint8_t> bytes = encodeFrame(f);
    return replies(board.receive(bytes.data(), bytes.size(), nullptr)).at(0);
  };
  EXPECT_TRUE(send(makeSetCalibration(0, 1, cal)).ack);
  EXPECT_EQ(send(makeSetCalibration(1, 5, cal)).status,
            static_cast<std::uint8_t>(NackError::kBadValue));
  ChannelCalibration wide = cal;
  wide.min_us = 400;
  EXPECT_EQ(send(makeSetCalibration(2, 1, wide)).status,
            static_cast<std::uint8_t>(NackError::kBadValue));
  board.reset();
  EXPECT_EQ(board.settings().channels[1].min_us, 1200) << "the emulated EEPROM survives a reset";
  EXPECT_EQ(board.settings().channels[0].min_us, 1000);
}

}  // namespace
