// MotorLink against the pty-backed servo emulator, in-process: the real TermiosSerialPort,
// the real protocol, fault injection on the board side. Waits use generous deadlines only;
// nothing asserts on how long anything took.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "sign_hand/actuate/motor_link.h"
#include "sign_hand/actuate/servo_emulator.h"
#include "sign_hand/actuate/termios_serial_port.h"

using namespace sign_hand::actuate;
using namespace std::chrono_literals;

namespace {

bool waitUntil(const std::function<bool()>& condition, std::chrono::seconds deadline = 15s) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return condition();
}

// Thread-safe record of what both ends saw.
struct Recorder {
  std::mutex mutex;
  std::vector<BoardCommand> received;  // board side, accepted frames
  std::vector<WrittenFrame> written;   // PC side, finished set transactions

  // Set frames the board accepted, one per seq: a retransmission (same seq, after an ACK lost
  // to a stall of the machine) is the same command applied again, not a new one.
  std::vector<std::vector<double>> receivedTargets() {
    std::lock_guard<std::mutex> lock(mutex);
    std::vector<std::vector<double>> out;
    int last_seq = -1;
    for (const BoardCommand& c : received) {
      if (c.type != MessageType::kSetFingers && c.type != MessageType::kSetWrist) continue;
      if (c.seq == last_seq) continue;
      last_seq = c.seq;
      out.push_back(c.targets);
    }
    return out;
  }
  std::vector<WrittenFrame> writtenCopy() {
    std::lock_guard<std::mutex> lock(mutex);
    return written;
  }
};

class MotorLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    link_path_ = ::testing::TempDir() + "sign_hand_test_servo_" + std::to_string(::getpid());
    ::unlink(link_path_.c_str());
    config_.group = JointGroup::kWrist;
    config_.ack_timeout = 0.3;
    config_.retries = 3;
    config_.reconnect_period = 0.05;
    config_.reconnect_period_max = 0.2;
    config_.heartbeat_period = 0.2;
  }
  void TearDown() override {
    link_.reset();
    emulator_.reset();
    ::unlink(link_path_.c_str());
  }

  void startEmulator(int fail_after = 0) {
    ServoEmulatorConfig ec;
    ec.link = link_path_;
    ec.group = config_.group;
    ec.fail_after = fail_after;
    ec.recreate_after = 0.3;
    emulator_ = std::make_unique<ServoEmulator>(
        ec,
        [this](const BoardCommand& c) {
          std::lock_guard<std::mutex> lock(rec_.mutex);
          rec_.received.push_back(c);
        },
        LogFn{});
    std::string error;
    ASSERT_TRUE(emulator_->start(error)) << error;
  }

  void startLink() {
    link_ = std::make_unique<MotorLink>(
        std::make_unique<TermiosSerialPort>(link_path_, 115200), config_,
        [this](const WrittenFrame& w) {
          std::lock_guard<std::mutex> lock(rec_.mutex);
          rec_.written.push_back(w);
        },
        [this](LogLevel, const std::string& m) {
          std::lock_guard<std::mutex> lock(log_mutex_);
          log_.push_back(m);
        },
        [this] { return static_cast<double>(++clock_); });
    link_->start();
  }

  static TargetCommand wrist(double value, const std::string& label = "") {
    TargetCommand c;
    c.targets = {value};
    c.source.label = label;
    return c;
  }

  std::string link_path_;
  MotorLinkConfig config_;
  Recorder rec_;
  std::mutex log_mutex_;
  std::vector<std::string> log_;
  std::atomic<int> clock_{0};  // a fake clock: ticks once per write
  std::unique_ptr<ServoEmulator> emulator_;
  std::unique_ptr<MotorLink> link_;
};

}  // namespace

TEST_F(MotorLinkTest, EnablesTheBoardThenDeliversCommandsInOrder) {
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled(); }));
  const std::vector<double> values = {0.5, 1.0, 0.0, 0.25};
  for (std::size_t i = 0; i < values.size(); ++i) {
    TargetCommand c = wrist(values[i], "L" + std::to_string(i));
    c.source.stamp = 100.0 + i;
    c.source.frame_id = static_cast<std::int64_t>(i);
    link_->submit(c);
    ASSERT_TRUE(waitUntil([&] { return rec_.writtenCopy().size() == i + 1; }));
  }
  const auto received = rec_.receivedTargets();
  ASSERT_EQ(received.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_DOUBLE_EQ(received[i][0], values[i]);

  const std::vector<WrittenFrame> written = rec_.writtenCopy();
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_TRUE(written[i].acknowledged);
    EXPECT_TRUE(written[i].enabled);
    EXPECT_EQ(written[i].source.label, "L" + std::to_string(i));
    EXPECT_DOUBLE_EQ(written[i].source.stamp, 100.0 + i);
    EXPECT_EQ(written[i].source.frame_id, static_cast<std::int64_t>(i));
    EXPECT_DOUBLE_EQ(written[i].targets[0], values[i]);
    if (i > 0) {
      EXPECT_GT(written[i].write_time, written[i - 1].write_time);
      EXPECT_NE(written[i].seq, written[i - 1].seq);
    }
  }
  {
    std::lock_guard<std::mutex> lock(rec_.mutex);
    ASSERT_FALSE(rec_.received.empty());
    EXPECT_EQ(rec_.received.front().type, MessageType::kEnable);  // torque before targets
  }
  const MotorLinkStats s = link_->stats();
  EXPECT_EQ(s.submitted, values.size());
  EXPECT_EQ(s.nacks, 0u);
  EXPECT_EQ(s.failed, 0u);
  EXPECT_GE(s.acks, values.size() + 1);
}

TEST_F(MotorLinkTest, LatestTargetWinsUnderLoad) {
  config_.ack_timeout = 1.0;  // the stalled first frame below holds the link for this long
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled(); }));
  emulator_->dropNextFrames(1);  // the first target's ACK never comes: the link is busy
  const int count = 200;
  for (int i = 1; i <= count; ++i) link_->submit(wrist(i / double(count)));
  ASSERT_TRUE(waitUntil([&] {
    const auto r = rec_.receivedTargets();
    return !r.empty() && r.back()[0] == 1.0;
  }));
  const auto received = rec_.receivedTargets();
  for (std::size_t i = 1; i < received.size(); ++i)
    EXPECT_GT(received[i][0], received[i - 1][0]) << "delivered out of order";
  const MotorLinkStats s = link_->stats();
  EXPECT_EQ(s.submitted, static_cast<std::size_t>(count));
  EXPECT_GT(s.superseded, 0u);
  EXPECT_LT(received.size(), static_cast<std::size_t>(count));
  EXPECT_DOUBLE_EQ(emulator_->targets()[0], 1.0);
}

TEST_F(MotorLinkTest, MissingAckIsRetransmitted) {
  config_.heartbeat_period = 0;  // no pings, so the dropped frames are the target's
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && link_->stats().acks >= 1; }));
  emulator_->dropNextFrames(2);
  link_->submit(wrist(0.75, "X"));
  ASSERT_TRUE(waitUntil([&] { return !rec_.writtenCopy().empty(); }));
  const WrittenFrame w = rec_.writtenCopy().front();
  EXPECT_TRUE(w.acknowledged);
  EXPECT_GE(w.attempts, 3);  // two lost, the third acknowledged (more if the machine stalls)
  EXPECT_DOUBLE_EQ(emulator_->targets()[0], 0.75);
  const MotorLinkStats s = link_->stats();
  EXPECT_GE(s.ack_timeouts, 2u);
  EXPECT_GE(s.retransmissions, 2u);
  EXPECT_EQ(s.failed, 0u);
  EXPECT_EQ(emulator_->stats().dropped, 2u);
}

TEST_F(MotorLinkTest, BadCrcNackIsRetransmitted) {
  config_.heartbeat_period = 0;
  config_.ack_timeout = 2.0;  // replies come at once; a long timeout rules out retries from stalls
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && link_->stats().acks >= 1; }));
  emulator_->nackNextFrames(2, NackError::kBadCrc);
  link_->submit(wrist(0.35));
  ASSERT_TRUE(waitUntil([&] { return !rec_.writtenCopy().empty(); }));
  const WrittenFrame w = rec_.writtenCopy().front();
  EXPECT_TRUE(w.acknowledged);
  EXPECT_GE(w.attempts, 3);
  EXPECT_DOUBLE_EQ(emulator_->targets()[0], 0.35);
  const MotorLinkStats s = link_->stats();
  EXPECT_EQ(s.nacks, 2u);
  EXPECT_GE(s.retransmissions, 2u);
  EXPECT_EQ(s.failed, 0u);
}

TEST_F(MotorLinkTest, PermanentNackIsNotRetriedAndIsReported) {
  config_.heartbeat_period = 0;
  config_.ack_timeout = 2.0;  // replies come at once; a long timeout rules out retries from stalls
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && link_->stats().acks >= 1; }));
  emulator_->nackNextFrames(1, NackError::kUnknownType);
  link_->submit(wrist(0.65));
  ASSERT_TRUE(waitUntil([&] { return !rec_.writtenCopy().empty(); }));
  const WrittenFrame w = rec_.writtenCopy().front();
  EXPECT_FALSE(w.acknowledged);
  EXPECT_EQ(w.attempts, 1);  // retrying would get the same answer
  EXPECT_EQ(link_->stats().nacks, 1u);
  EXPECT_EQ(link_->stats().retransmissions, 0u);
  std::lock_guard<std::mutex> lock(log_mutex_);
  bool reported = false;
  for (const std::string& m : log_) reported |= m.find("unknown_type") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST_F(MotorLinkTest, DisabledNackResynchronisesTheTorqueState) {
  config_.heartbeat_period = 0;
  config_.ack_timeout = 2.0;  // replies come at once; a long timeout rules out retries from stalls
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && link_->stats().acks >= 1; }));
  // As if the board had reset without the USB device going away: it refuses the target.
  emulator_->nackNextFrames(1, NackError::kDisabled);
  link_->submit(wrist(0.45));
  // The link re-sends the enable state, then the target.
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 0.45; }));
  std::lock_guard<std::mutex> lock(rec_.mutex);
  std::size_t enables = 0;
  for (const BoardCommand& c : rec_.received) enables += c.type == MessageType::kEnable;
  EXPECT_GE(enables, 2u);
}

TEST_F(MotorLinkTest, GivesUpAfterRetriesAndReportsUnacknowledged) {
  config_.retries = 2;
  config_.heartbeat_period = 0;  // no pings to soak up the drops
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && link_->stats().acks >= 1; }));
  emulator_->dropNextFrames(3);  // all three attempts
  link_->submit(wrist(0.2));
  ASSERT_TRUE(waitUntil([&] { return !rec_.writtenCopy().empty(); }));
  const WrittenFrame w = rec_.writtenCopy().front();
  EXPECT_FALSE(w.acknowledged);
  EXPECT_EQ(w.attempts, 3);
  const MotorLinkStats s = link_->stats();
  EXPECT_GE(s.failed, 1u);
  EXPECT_GE(s.retransmissions, 2u);
  EXPECT_GE(s.ack_timeouts, 3u);
  // The link probes the silent board, finds it again and re-sends the target.
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 0.2; }));
}

TEST_F(MotorLinkTest, PortThatAppearsLaterIsOpenedAndGetsTheWaitingTarget) {
  startLink();  // nothing at the path yet
  link_->submit(wrist(0.9, "C"));
  ASSERT_TRUE(waitUntil([&] { return link_->stats().open_failures >= 2; }));
  EXPECT_FALSE(link_->connected());
  startEmulator();
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 0.9; }));
  EXPECT_TRUE(link_->connected());
  std::lock_guard<std::mutex> lock(log_mutex_);
  bool reported = false;
  for (const std::string& m : log_) reported |= m.find(link_path_) != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST_F(MotorLinkTest, VanishingPortReconnectsAndResendsTheCurrentTarget) {
  startEmulator();
  startLink();
  link_->submit(wrist(0.1, "X"));
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 0.1; }));
  EXPECT_EQ(emulator_->generation(), 1);

  emulator_->hangUp(0.3);  // unplugged; a new pty appears behind the same link
  ASSERT_TRUE(waitUntil([&] { return emulator_->generation() == 2; }));
  // The new board booted disabled at rest; the link must enable it and restore the target.
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && emulator_->targets()[0] == 0.1; }));
  const MotorLinkStats s = link_->stats();
  EXPECT_GE(s.disconnects, 1u);
  EXPECT_GE(s.reconnects, 1u);

  link_->submit(wrist(0.6));  // and the link carries on
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 0.6; }));
}

TEST_F(MotorLinkTest, EmulatorFailAfterExercisesTheSameReconnectPath) {
  startEmulator(/*fail_after=*/3);  // enable + 2 targets, then it hangs up
  startLink();
  link_->submit(wrist(0.3));
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 0.3; }));
  link_->submit(wrist(0.4));
  ASSERT_TRUE(waitUntil([&] { return emulator_->generation() >= 2; }));
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && emulator_->targets()[0] == 0.4; }));
  EXPECT_GE(link_->stats().reconnects, 1u);
}

TEST_F(MotorLinkTest, DisabledLinkHoldsTargetsAndSendsTheLatestOnEnable) {
  config_.enabled_on_start = false;
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return link_->connected() && link_->stats().acks >= 1; }));
  EXPECT_FALSE(emulator_->enabled());
  link_->submit(wrist(0.0));
  link_->submit(wrist(1.0, "C"));
  link_->setEnabled(true);
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets()[0] == 1.0; }));
  EXPECT_TRUE(emulator_->enabled());
  link_->setEnabled(false);
  ASSERT_TRUE(waitUntil([&] { return !emulator_->enabled(); }));
  const MotorLinkStats s = link_->stats();
  EXPECT_EQ(s.held_while_disabled, 2u);
  // The link never sent a set frame to a disabled board (which would NACK it).
  EXPECT_EQ(emulator_->stats().disabled, 0u);
  const auto received = rec_.receivedTargets();
  ASSERT_EQ(received.size(), 1u);  // only the latest held target
  EXPECT_DOUBLE_EQ(received[0][0], 1.0);
}

TEST_F(MotorLinkTest, HandGroupSendsFiveFingers) {
  config_.group = JointGroup::kHand;
  startEmulator();
  startLink();
  TargetCommand c;
  c.targets = {0, 1, 0, 0, 0};
  c.source.label = "1";
  link_->submit(c);
  ASSERT_TRUE(waitUntil([&] { return emulator_->targets() == c.targets; }));
}

TEST_F(MotorLinkTest, BoardThatStopsAnsweringIsReportedWhileCommandsFlow) {
  // Issue 15: with targets coming at 20 Hz every retransmission is superseded by a newer
  // target, so no transaction ever "gives up"; the silence must be reported all the same,
  // once, counted, and warned about at a bounded rate; and cleared when the board answers.
  config_.ack_timeout = 0.1;
  startEmulator();
  startLink();
  ASSERT_TRUE(waitUntil([&] { return emulator_->enabled() && link_->stats().acks >= 1; }));
  std::atomic<bool> feeding{true};
  std::thread feeder([&] {
    for (int i = 0; feeding; ++i) {
      link_->submit(wrist((i % 10) / 10.0));
      std::this_thread::sleep_for(50ms);
    }
  });
  emulator_->dropNextFrames(1000000);
  const bool reported = waitUntil([&] { return link_->stats().board_silent; });
  const MotorLinkStats during = link_->stats();
  std::this_thread::sleep_for(
      1500ms);  // stays silent: no second "silence", a bounded number of lines
  const MotorLinkStats later = link_->stats();
  emulator_->dropNextFrames(0);
  const bool recovered =
      waitUntil([&] { return !link_->stats().board_silent && link_->stats().acks > later.acks; });
  feeding = false;
  feeder.join();
  ASSERT_TRUE(reported) << formatStats(link_->stats());
  EXPECT_EQ(during.board_silences, 1u);
  EXPECT_EQ(later.board_silences, 1u);
  EXPECT_TRUE(later.board_silent);
  // The link's own measure of how long the board had been silent when it was first reported.
  EXPECT_LT(during.silent_for, 1.0);
  EXPECT_TRUE(recovered) << formatStats(link_->stats());
  std::lock_guard<std::mutex> lock(log_mutex_);
  int warnings = 0;
  bool answered_again = false;
  for (const std::string& m : log_) {
    if (m.find("board not acknowledging") != std::string::npos) ++warnings;
    if (m.find("board answers again") != std::string::npos) answered_again = true;
  }
  EXPECT_GE(warnings, 1);
  EXPECT_LE(warnings, 3);  // ~1.5 s silent at one line per 2 s (plus the first)
  EXPECT_TRUE(answered_again);
  EXPECT_NE(formatStats(later).find("board SILENT"), std::string::npos);
}
