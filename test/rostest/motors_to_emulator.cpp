// Node-level test: Predictions and enable switches in, what the emulated boards accepted out.
// The tests run in order and build on each other's state (one launch); every wait is a
// generous deadline, never a timing assertion.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "command_topics.h"
#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"

namespace {

using sign_hand_test::same;
using sign_hand_test::Targets;
using sign_hand_test::Topic;
using sign_hand_test::waitFor;

class MotorsToEmulator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh;
    hand_pub_ = nh.advertise<sign_hand::Prediction>("/position_hand", 10);
    wrist_pub_ = nh.advertise<sign_hand::Prediction>("/position_wrist", 10);
    hand_enable_pub_ = nh.advertise<std_msgs::Bool>("/enable_motors_hand", 1);
    wrist_enable_pub_ = nh.advertise<std_msgs::Bool>("/enable_motors_wrist", 1);
    subs_.push_back(nh.subscribe("/hand_servo_emulator/received", 50, onHandReceived));
    subs_.push_back(nh.subscribe("/wrist_servo_emulator/received", 50, onWristReceived));
    subs_.push_back(nh.subscribe("/hand_motor_node/commands_written", 50, onHandWritten));
    subs_.push_back(nh.subscribe("/hand_servo_emulator/enabled", 5, onHandEnabled));
    flaky_pub_ = nh.advertise<sign_hand::Prediction>("/flaky/position_hand", 10);
    subs_.push_back(nh.subscribe("/flaky_servo_emulator/received", 50, onFlakyReceived));
    subs_.push_back(nh.subscribe("/flaky_servo_emulator/enabled", 20, onFlakyEnabled));
    wrist_silent_pub_ = nh.advertise<std_msgs::Bool>("/wrist_servo_emulator/silent", 1);
    subs_.push_back(nh.subscribe("/rosout", 200, onLog));
  }
  // Lines the wrist motor node logged containing `text`, with their wall receive times.
  static void onLog(const rosgraph_msgs::Log::ConstPtr& m) {
    if (m->name != "/wrist_motor_node") return;
    std::lock_guard<std::mutex> lock(log_mutex_);
    wrist_log_.emplace_back(ros::WallTime::now().toSec(), m->msg);
  }
  static std::vector<std::pair<double, std::string>> wristLog() {
    std::lock_guard<std::mutex> lock(log_mutex_);
    return wrist_log_;
  }
  static void TearDownTestSuite() {
    subs_.clear();
    hand_pub_.shutdown();
    wrist_pub_.shutdown();
    hand_enable_pub_.shutdown();
    wrist_enable_pub_.shutdown();
    flaky_pub_.shutdown();
    wrist_silent_pub_.shutdown();
  }

  void SetUp() override {
    // Everyone is connected: the nodes to our publishers, the emulators to our subscribers.
    ASSERT_TRUE(waitFor([] {
      return hand_pub_.getNumSubscribers() > 0 && wrist_pub_.getNumSubscribers() > 0 &&
             hand_enable_pub_.getNumSubscribers() > 0 && subs_[0].getNumPublishers() > 0 &&
             subs_[1].getNumPublishers() > 0 && subs_[2].getNumPublishers() > 0;
    }));
  }

  static void onHandReceived(const sign_hand::MotorCommand::ConstPtr& m) { hand_received_.add(*m); }
  static void onWristReceived(const sign_hand::MotorCommand::ConstPtr& m) {
    wrist_received_.add(*m);
  }
  static void onHandWritten(const sign_hand::MotorCommand::ConstPtr& m) { hand_written_.add(*m); }
  static void onHandEnabled(const std_msgs::Bool::ConstPtr& m) { hand_board_enabled_ = m->data; }
  static void onFlakyReceived(const sign_hand::MotorCommand::ConstPtr& m) {
    flaky_received_.add(*m);
  }
  // Each "enable on" is one (re)connection of the node to a (new) pty.
  static void onFlakyEnabled(const std_msgs::Bool::ConstPtr& m) {
    if (m->data) ++flaky_connections_;
  }

  static sign_hand::Prediction prediction(const std::string& label, bool rejected = false) {
    sign_hand::Prediction p;
    p.header.stamp = ros::Time::now();
    p.source_frame_id = ++frame_id_;
    p.label = label;
    p.confidence = rejected ? 0.2f : 0.9f;
    p.kind = sign_hand::Prediction::KIND_STATIC;
    p.rejected = rejected;
    return p;
  }
  static sign_hand::Prediction manual(const Targets& targets) {
    sign_hand::Prediction p = prediction("");
    p.kind = sign_hand::Prediction::KIND_MANUAL;
    p.source_frame_id = -1;
    p.targets = targets;
    return p;
  }

  // Waits until `topic` has a message after index `from` with `targets`; returns its index.
  static long waitForTargets(Topic& topic, std::size_t from, const Targets& targets) {
    long found = -1;
    waitFor([&] {
      const auto msgs = topic.copy();
      for (std::size_t i = from; i < msgs.size(); ++i)
        if (same(msgs[i].targets, targets)) {
          found = static_cast<long>(i);
          return true;
        }
      return false;
    });
    return found;
  }

  static ros::Publisher hand_pub_, wrist_pub_, hand_enable_pub_, wrist_enable_pub_, flaky_pub_,
      wrist_silent_pub_;
  static std::mutex log_mutex_;
  static std::vector<std::pair<double, std::string>> wrist_log_;
  static std::vector<ros::Subscriber> subs_;
  static Topic hand_received_, wrist_received_, hand_written_, flaky_received_;
  static std::atomic<int> flaky_connections_;
  static std::atomic<bool> hand_board_enabled_;
  static int frame_id_;
};

ros::Publisher MotorsToEmulator::hand_pub_, MotorsToEmulator::wrist_pub_,
    MotorsToEmulator::hand_enable_pub_, MotorsToEmulator::wrist_enable_pub_,
    MotorsToEmulator::flaky_pub_, MotorsToEmulator::wrist_silent_pub_;
std::mutex MotorsToEmulator::log_mutex_;
std::vector<std::pair<double, std::string>> MotorsToEmulator::wrist_log_;
std::vector<ros::Subscriber> MotorsToEmulator::subs_;
Topic MotorsToEmulator::hand_received_, MotorsToEmulator::wrist_received_,
    MotorsToEmulator::hand_written_, MotorsToEmulator::flaky_received_;
std::atomic<int> MotorsToEmulator::flaky_connections_{0};
std::atomic<bool> MotorsToEmulator::hand_board_enabled_{false};
int MotorsToEmulator::frame_id_ = 100;

}  // namespace

TEST_F(MotorsToEmulator, DigitOneReachesBothBoardsAsInTheThesis) {
  sign_hand::Prediction p = prediction("1");
  p.header.stamp = ros::Time(1234.5);
  p.source_frame_id = 42;
  hand_pub_.publish(p);
  wrist_pub_.publish(p);
  const long h = waitForTargets(hand_received_, 0, {0, 1, 0, 0, 0});
  ASSERT_GE(h, 0) << "hand board never got [0,1,0,0,0]";
  EXPECT_TRUE(hand_received_.copy()[h].acknowledged);
  EXPECT_TRUE(hand_received_.copy()[h].enabled);
  ASSERT_GE(waitForTargets(wrist_received_, 0, {0.5}), 0) << "wrist board never got 0.5";

  // The node's own record of the write carries the prediction's provenance.
  const long w = waitForTargets(hand_written_, 0, {0, 1, 0, 0, 0});
  ASSERT_GE(w, 0);
  const sign_hand::MotorCommand written = hand_written_.copy()[w];
  EXPECT_EQ(written.label, "1");
  EXPECT_EQ(written.source_frame_id, 42);
  EXPECT_DOUBLE_EQ(written.source_stamp.toSec(), 1234.5);
  EXPECT_TRUE(written.acknowledged);
  EXPECT_TRUE(written.enabled);
  EXPECT_FALSE(written.header.stamp.isZero());
  EXPECT_EQ(written.sequence, hand_received_.copy()[h].sequence);
}

TEST_F(MotorsToEmulator, LetterCTurnsTheWristToPlus45) {
  const std::size_t hand_from = hand_received_.size();
  const std::size_t wrist_from = wrist_received_.size();
  hand_pub_.publish(prediction("C"));
  wrist_pub_.publish(prediction("C"));
  EXPECT_GE(waitForTargets(wrist_received_, wrist_from, {1.0}), 0);
  EXPECT_GE(waitForTargets(hand_received_, hand_from, {0.5, 0.5, 0.5, 0.5, 0.5}), 0);
}

TEST_F(MotorsToEmulator, RejectedPredictionsAndUnknownLabelsMoveNothing) {
  const std::size_t hand_from = hand_received_.size();
  const std::size_t wrist_from = wrist_received_.size();
  // Same-topic messages are handled in order, so once the marker after them arrives, anything
  // they caused would have arrived first.
  hand_pub_.publish(prediction("5", /*rejected=*/true));
  hand_pub_.publish(prediction("no_such_posture"));
  wrist_pub_.publish(prediction("X", /*rejected=*/true));
  hand_pub_.publish(prediction("A"));
  wrist_pub_.publish(prediction("L"));
  ASSERT_GE(waitForTargets(hand_received_, hand_from, {0, 0, 0, 0, 0}), 0);
  ASSERT_GE(waitForTargets(wrist_received_, wrist_from, {0.5}), 0);
  EXPECT_EQ(hand_received_.distinctSince(hand_from), 1u)
      << "something besides 'A' reached the hand board";
  EXPECT_EQ(wrist_received_.distinctSince(wrist_from), 1u)
      << "something besides 'L' reached the wrist board";
}

TEST_F(MotorsToEmulator, ManualTargetsAreClampedAndWrongCountsIgnored) {
  std::size_t hand_from = hand_received_.size();
  const std::size_t wrist_from = wrist_received_.size();
  hand_pub_.publish(manual({0.2f, 0.4f, 0.6f, 0.8f, 1.3f}));
  wrist_pub_.publish(manual({0.25f}));
  const long h = waitForTargets(hand_received_, hand_from, {0.2f, 0.4f, 0.6f, 0.8f, 1.0f});
  ASSERT_GE(h, 0);
  ASSERT_GE(waitForTargets(wrist_received_, wrist_from, {0.25f}), 0);

  hand_from = hand_received_.size();
  hand_pub_.publish(manual({0.5f}));  // one value for five fingers: an operator error
  hand_pub_.publish(prediction("Y"));
  ASSERT_GE(waitForTargets(hand_received_, hand_from, {1, 0, 0, 0, 1}), 0);
  EXPECT_EQ(hand_received_.distinctSince(hand_from), 1u)
      << "the wrong-count command moved the hand";
}

TEST_F(MotorsToEmulator, DisabledHandHoldsThePostureUntilEnabled) {
  ASSERT_TRUE(waitFor([] { return hand_board_enabled_.load(); }));
  std_msgs::Bool off;
  off.data = false;
  hand_enable_pub_.publish(off);
  ASSERT_TRUE(waitFor([] { return !hand_board_enabled_.load(); })) << "board never disabled";

  const std::size_t hand_from = hand_received_.size();
  hand_pub_.publish(prediction("5"));
  // Give the node a moment to take "5" before the enable (the two topics are not ordered with
  // respect to each other); either order must end with the hand open and enabled.
  ros::WallDuration(0.5).sleep();
  std_msgs::Bool on;
  on.data = true;
  hand_enable_pub_.publish(on);
  const long h = waitForTargets(hand_received_, hand_from, {1, 1, 1, 1, 1});
  ASSERT_GE(h, 0) << "the held posture was not sent after enabling";
  EXPECT_TRUE(hand_received_.copy()[h].enabled);
  EXPECT_TRUE(hand_board_enabled_.load());
}

TEST_F(MotorsToEmulator, NodeSurvivesABoardThatKeepsHangingUp) {
  ASSERT_TRUE(waitFor([] { return flaky_pub_.getNumSubscribers() > 0; }));
  // Each posture must get through although the board drops the line every 4 frames; the node
  // reconnects and re-sends the current target each time.
  const std::vector<std::pair<std::string, Targets>> postures = {
      {"1", {0, 1, 0, 0, 0}}, {"2", {0, 1, 1, 0, 0}}, {"3", {1, 1, 1, 0, 0}},
      {"4", {0, 1, 1, 1, 1}}, {"5", {1, 1, 1, 1, 1}}, {"Y", {1, 0, 0, 0, 1}}};
  for (const auto& [label, targets] : postures) {
    const std::size_t from = flaky_received_.size();
    flaky_pub_.publish(prediction(label));
    ASSERT_GE(waitForTargets(flaky_received_, from, targets), 0)
        << "'" << label << "' never reached the flaky board";
  }
  EXPECT_GE(flaky_connections_.load(), 2) << "the board never hung up: nothing was tested";
}

TEST_F(MotorsToEmulator, NonFiniteManualTargetsSendNothing) {
  // Issue 15: `{kind: 2, targets: [.nan]}` on /position_wrist used to send wrist 0 (-45 deg).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::size_t wrist_from = wrist_received_.size();
  std::size_t hand_from = hand_received_.size();
  wrist_pub_.publish(manual({nan}));
  wrist_pub_.publish(manual({-inf}));
  hand_pub_.publish(manual({0.2f, nan, 0.6f, 0.8f, 1.0f}));
  wrist_pub_.publish(manual({0.6f}));  // then a good one: it must be the only one received
  hand_pub_.publish(manual({0.3f, 0.3f, 0.3f, 0.3f, 0.3f}));
  ASSERT_GE(waitForTargets(wrist_received_, wrist_from, {0.6f}), 0);
  ASSERT_GE(waitForTargets(hand_received_, hand_from, {0.3f, 0.3f, 0.3f, 0.3f, 0.3f}), 0);
  for (const auto& m : wrist_received_.copy())
    for (float t : m.targets) EXPECT_TRUE(std::isfinite(t));
  EXPECT_EQ(wrist_received_.distinctSince(wrist_from), 1u) << "a non-finite target moved the wrist";
  EXPECT_EQ(hand_received_.distinctSince(hand_from), 1u) << "a non-finite target moved the hand";
}

TEST_F(MotorsToEmulator, ABoardThatStopsAnsweringIsReportedWhileCommandsFlow) {
  // Issue 15: with commands at 20 Hz the silence used to show only when they paused (8.6 s).
  ASSERT_TRUE(waitFor([] { return wrist_silent_pub_.getNumSubscribers() > 0; }));
  std_msgs::Bool on;
  on.data = true;
  wrist_silent_pub_.publish(on);
  ros::WallDuration(0.3).sleep();  // the emulator takes the switch
  const std::size_t log_from = wristLog().size();
  const double start = ros::WallTime::now().toSec();
  double reported_at = -1.0;
  std::string line;
  for (int i = 0; i < 200 && reported_at < 0.0; ++i) {  // at most 10 s of commands at 20 Hz
    wrist_pub_.publish(manual({0.3f + 0.02f * static_cast<float>(i % 10)}));
    ros::WallDuration(0.05).sleep();
    const auto log = wristLog();
    for (std::size_t k = log_from; k < log.size(); ++k)
      if (log[k].second.find("board not acknowledging") != std::string::npos) {
        reported_at = log[k].first;
        line = log[k].second;
        break;
      }
  }
  std_msgs::Bool off;
  off.data = false;
  wrist_silent_pub_.publish(off);
  ASSERT_GE(reported_at, 0.0) << "the silent board was never reported";
  std::printf(
      "silent board reported %.2f s after the commands started (wall, incl. the log path): %s\n",
      reported_at - start, line.c_str());
  // The node's own measure, in the line: "no answer for 0.10 s".
  const std::size_t at = line.find("no answer for ");
  ASSERT_NE(at, std::string::npos) << line;
  EXPECT_LT(std::stod(line.substr(at + 14)), 1.0) << line;
  // It answers again: the next command arrives, and the recovery is logged.
  const std::size_t wrist_from = wrist_received_.size();
  ros::WallDuration(0.3).sleep();
  wrist_pub_.publish(manual({0.9f}));
  ASSERT_GE(waitForTargets(wrist_received_, wrist_from, {0.9f}), 0);
  EXPECT_TRUE(waitFor([&] {
    for (const auto& [t, m] : wristLog())
      if (m.find("board answers again") != std::string::npos) return true;
    return false;
  }));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "motors_to_emulator_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
