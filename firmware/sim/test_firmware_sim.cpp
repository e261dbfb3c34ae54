// The real firmware images on simavr, in simulated time: protocol answers, the pulse widths on
// the pins (within one timer tick of the calibration), the slew limit, calibration in EEPROM
// across a reset, garbage on the line, the link timeout, and byte-for-byte agreement with the
// host's ServoBoard, which runs the same portable protocol code.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "avr_board.h"
#include "sign_hand/actuate/servo_board.h"
#include "sim_link.h"

namespace {

using namespace sign_hand::actuate;
using sign_hand::firmware_sim::AvrBoard;
using sign_hand::firmware_sim::firmwareImage;
using sign_hand::firmware_sim::Pulse;
using sign_hand::firmware_sim::SimLink;

constexpr double kCyclesPerUs = AvrBoard::kFrequency / 1e6;
constexpr double kTickCycles = 8;  // Timer1 at clk/8: one tick = 0.5 us = 8 cycles

// What the calibration promises, computed independently of the firmware's integer code.
double expectedWidthUs(double target, double min_us = 1000, double max_us = 2000,
                       bool inverted = false) {
  const double t = inverted ? 1.0 - target : target;
  return min_us + t * (max_us - min_us);
}

double widthUs(const Pulse& p) { return p.width() / kCyclesPerUs; }

class FirmwareSim : public ::testing::Test {
 protected:
  void load(const std::string& kind, int channels) {
    std::string error;
    ASSERT_TRUE(board_.load(firmwareImage(kind), channels, error)) << error;
    ASSERT_TRUE(board_.runSeconds(0.01)) << board_.error();
  }
  Reply transact(const Frame& f) {
    Reply r;
    EXPECT_TRUE(link_.transact(f, r)) << "no answer to " << messageTypeName(f.type);
    return r;
  }
  Frame fingers(const std::vector<double>& t) {
    return makeSetTargets(link_.nextSeq(), JointGroup::kHand, t);
  }
  // Runs until every channel's last pulse is the same over `frames` consecutive frames.
  void settle(double max_seconds = 2.0) {
    std::vector<std::uint64_t> last(board_.channels(), 0);
    int stable = 0;
    const double until = board_.seconds() + max_seconds;
    while (board_.seconds() < until && stable < 3) {
      ASSERT_TRUE(board_.runSeconds(0.02)) << board_.error();
      bool same = true;
      for (int c = 0; c < board_.channels(); ++c) {
        Pulse p;
        if (!board_.lastPulse(c, p)) {
          same = false;
          continue;
        }
        if (p.width() != last[c]) same = false;
        last[c] = p.width();
      }
      stable = same ? stable + 1 : 0;
    }
  }
  void expectWidths(const std::vector<double>& us) {
    for (int c = 0; c < static_cast<int>(us.size()); ++c) {
      Pulse p;
      ASSERT_TRUE(board_.lastPulse(c, p)) << "channel " << c << " never pulsed";
      EXPECT_NEAR(static_cast<double>(p.width()), us[c] * kCyclesPerUs, kTickCycles)
          << "channel " << c << ": " << widthUs(p) << " us, expected " << us[c];
      EXPECT_GT(board_.seconds() - p.fall / double(AvrBoard::kFrequency), -1e-9);
      EXPECT_LT(board_.seconds() - p.fall / double(AvrBoard::kFrequency), 0.025)
          << "stale pulse, channel " << c;
    }
  }

  AvrBoard board_;
  SimLink link_{board_};
};

TEST_F(FirmwareSim, BootsSilentThenDrivesCalibratedWidths) {
  load("hand", 5);
  ASSERT_TRUE(board_.runSeconds(0.1));
  for (int c = 0; c < 5; ++c) EXPECT_EQ(board_.pulses(c), 0u) << "torque is off at boot";
  // A set command while torque is off is refused, as the protocol says.
  Reply r = transact(fingers({0, 1, 0, 0, 0}));
  EXPECT_FALSE(r.ack);
  EXPECT_EQ(r.status, static_cast<std::uint8_t>(NackError::kDisabled));
  r = transact(makeEnable(link_.nextSeq(), true));
  EXPECT_TRUE(r.ack);
  EXPECT_EQ(r.status & kFlagEnabled, kFlagEnabled);
  settle();
  expectWidths({2000, 2000, 2000, 2000, 2000});  // rest: fingers open = 10000 = max_us

  const std::vector<double> pose0 = {0.40, 0.45, 0.45, 0.45, 0.45};  // config/poses.yaml "0"
  EXPECT_TRUE(transact(fingers(pose0)).ack);
  settle();
  std::vector<double> us;
  for (double t : pose0) us.push_back(expectedWidthUs(t));
  expectWidths(us);
  // 50 Hz: consecutive pulses of one channel 20 ms apart.
  Pulse a, b;
  ASSERT_TRUE(board_.lastPulse(0, a));
  ASSERT_TRUE(board_.runSeconds(0.02));
  ASSERT_TRUE(board_.lastPulse(0, b));
  EXPECT_NEAR((b.rise - a.rise) / kCyclesPerUs, 20000.0, 0.5);
}

TEST_F(FirmwareSim, SlewLimitBoundsEveryStep) {
  load("hand", 5);
  EXPECT_TRUE(transact(makeEnable(link_.nextSeq(), true)).ack);
  settle();
  std::vector<double> widths;
  board_.onPulse([&](int c, const Pulse& p) {
    if (c == 1) widths.push_back(widthUs(p));
  });
  EXPECT_TRUE(transact(fingers({1, 0, 1, 1, 1})).ack);  // index: 2000 -> 1000 us at once
  settle();
  ASSERT_GT(widths.size(), 10u);
  // Default slew: 2000 us/s = 40 us per 20 ms frame; the full range takes 25 frames.
  for (std::size_t i = 1; i < widths.size(); ++i)
    EXPECT_LE(std::fabs(widths[i] - widths[i - 1]), 40.0 + 0.5) << "frame " << i;
  EXPECT_NEAR(widths.back(), 1000.0, 0.5);
  EXPECT_GE(widths.size(), 25u);
}

TEST_F(FirmwareSim, CalibrationIsStoredInEepromAndSurvivesReset) {
  load("hand", 5);
  ChannelCalibration cal;
  cal.min_us = 1100;
  cal.max_us = 1900;
  cal.flags = kCalInverted;
  cal.slew_us_per_s = 0;  // no limit
  EXPECT_TRUE(transact(makeSetCalibration(link_.nextSeq(), 2, cal)).ack);
  ChannelCalibration bad = cal;
  bad.max_us = 3000;
  Reply r = transact(makeSetCalibration(link_.nextSeq(), 2, bad));
  EXPECT_FALSE(r.ack);
  EXPECT_EQ(r.status, static_cast<std::uint8_t>(NackError::kBadValue));
  EXPECT_FALSE(transact(makeSetCalibration(link_.nextSeq(), 5, cal)).ack) << "no channel 5";
  ASSERT_TRUE(board_.runSeconds(0.1));  // EEPROM programming

  board_.reset();
  ASSERT_TRUE(board_.runSeconds(0.05));
  EXPECT_TRUE(transact(makeEnable(link_.nextSeq(), true)).ack);
  EXPECT_TRUE(transact(fingers({0.25, 0.25, 0.25, 0.25, 0.25})).ack);
  settle();
  expectWidths({1250, 1250, expectedWidthUs(0.25, 1100, 1900, true), 1250, 1250});
}

TEST_F(FirmwareSim, GarbageOnTheLineIsSkippedAndCounted) {
  load("hand", 5);
  EXPECT_TRUE(transact(makeEnable(link_.nextSeq(), true)).ack);
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> byte(0, 255);
  int answered = 0;
  std::vector<double> target;
  for (int i = 0; i < 40; ++i) {
    std::vector<std::uint8_t> noise(1 + i % 23);
    for (auto& b : noise) b = static_cast<std::uint8_t>(byte(rng));
    if (i % 5 == 0) noise.insert(noise.end(), {kSync0, kSync1, 0x33});  // a false start
    board_.write(noise);
    target = {i / 40.0, 1 - i / 40.0, 0.5, 0.1, 0.9};
    const Frame f = fingers(target);
    // The frame may be NACKed bad_crc when noise completed a false candidate; a PC retransmits.
    for (int attempt = 0; attempt < 4; ++attempt) {
      bool acked = false;
      for (const Frame& reply : link_.sendRaw(encodeFrame(f), 0.1)) {
        Reply r;
        if (parseReply(reply, r) && r.ack && r.seq == f.seq) acked = true;
      }
      if (acked) {
        ++answered;
        break;
      }
      ASSERT_TRUE(board_.runSeconds(0.01));
    }
  }
  EXPECT_EQ(answered, 40);
  settle();
  board_.takeOutput();  // late duplicate answers (a frame both NACKed inside noise and ACKed)
  std::vector<double> us;
  for (double t : target) us.push_back(expectedWidthUs(t));
  expectWidths(us);
  const std::vector<Frame> status = link_.send(makeGetStatus(link_.nextSeq()));
  ASSERT_EQ(status.size(), 1u);
  StatusReport s;
  ASSERT_TRUE(parseStatus(status[0], s))
      << messageTypeName(status[0].type) << " " << toHex(status[0].payload);
  EXPECT_GT(s.garbage_bytes, 100u);
  EXPECT_EQ(s.rx_overruns, 0u);
  EXPECT_EQ(s.channels, 5u);
}

TEST_F(FirmwareSim, LinkLossRestsTheJointsThenCutsTorque) {
  load("wrist", 1);
  EXPECT_TRUE(transact(makeSetLinkTimeout(link_.nextSeq(), 500)).ack);
  EXPECT_TRUE(transact(makeEnable(link_.nextSeq(), true)).ack);
  EXPECT_TRUE(transact(makeSetTargets(link_.nextSeq(), JointGroup::kWrist, {1.0})).ack);
  settle();
  expectWidths({2000});
  EXPECT_TRUE(transact(makePing(link_.nextSeq())).ack);  // the PC's last word
  const double silent_from = board_.seconds();
  double last_pulse_end = 0;
  Pulse last;
  board_.onPulse([&](int, const Pulse& p) {
    last = p;
    last_pulse_end = p.fall / double(AvrBoard::kFrequency);
  });
  ASSERT_TRUE(board_.runSeconds(2.0));  // the PC says nothing
  // Timeout 0.5 s, then 2000 -> 1500 us at 2000 us/s = 0.25 s, then silence.
  EXPECT_NEAR(widthUs(last), 1500.0, 0.5) << "the last pulse is the rest position";
  EXPECT_LT(last_pulse_end - silent_from, 0.5 + 0.25 + 0.06);
  EXPECT_GT(last_pulse_end - silent_from, 0.5);
  const std::vector<Frame> status = link_.send(makeGetStatus(link_.nextSeq()));
  ASSERT_EQ(status.size(), 1u);
  StatusReport s;
  ASSERT_TRUE(parseStatus(status[0], s));
  EXPECT_EQ(s.flags & kFlagEnabled, 0);
  EXPECT_EQ(s.flags & kFlagLinkLost, kFlagLinkLost);
  EXPECT_EQ(s.link_timeout_ms, 500u);
  EXPECT_EQ(s.pulse_qus[0], 0u) << "not driven";
  // Enabling again clears the reason.
  Reply r = transact(makeEnable(link_.nextSeq(), true));
  EXPECT_EQ(r.status, kFlagEnabled);
}

TEST_F(FirmwareSim, AnswersByteForByteLikeTheHostBoard) {
  // The same stream, garbage included, into the firmware and into the host's ServoBoard: the
  // replies must be identical, because both run board_protocol.cpp.
  load("hand", 5);
  ServoBoard host(JointGroup::kHand);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> from_host, from_fw;
  FrameDecoder dummy;
  for (int i = 0; i < 60; ++i) {
    std::vector<std::uint8_t> chunk;
    switch (i % 6) {
      case 0:
        chunk = encodeFrame(makeEnable(i, i % 12 == 0));
        break;
      case 1:
        chunk = encodeFrame(makeSetTargets(i, JointGroup::kHand, {0.1, 0.2, 0.3, 0.4, 0.5}));
        break;
      case 2:
        chunk = encodeFrame(makeSetTargets(i, JointGroup::kWrist, {0.5}));
        break;  // unknown here
      case 3:
        chunk = encodeFrame(makePing(i));
        chunk[6] ^= 0x40;
        break;  // bad CRC
      case 4:
        for (int k = 0; k < 7; ++k) chunk.push_back(static_cast<std::uint8_t>(byte(rng)));
        break;
      case 5:
        chunk = encodeFrame(Frame{static_cast<std::uint8_t>(i), 0x01, {1, 2, 3}});
        break;  // bad length
    }
    const std::vector<std::uint8_t> h = host.receive(chunk.data(), chunk.size(), nullptr);
    from_host.insert(from_host.end(), h.begin(), h.end());
    board_.write(chunk);
    ASSERT_TRUE(board_.runSeconds(0.01));
    const std::vector<std::uint8_t> f = board_.takeOutput();
    from_fw.insert(from_fw.end(), f.begin(), f.end());
  }
  ASSERT_TRUE(board_.runSeconds(0.05));
  const std::vector<std::uint8_t> f = board_.takeOutput();
  from_fw.insert(from_fw.end(), f.begin(), f.end());
  EXPECT_GT(from_host.size(), 200u);
  EXPECT_EQ(toHex(from_fw), toHex(from_host));
}

}  // namespace
