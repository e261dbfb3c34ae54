// Node-level test of gesture playback: what the emulated boards accepted while the motor nodes
// played "no" (wrist) and "grab" (hand) from config/trajectories.yaml, and a static label cutting
// a gesture short. The tests run in order on one launch; every wait is a generous deadline, and
// nothing asserts on how long anything took (a loaded machine drops samples, which the link's
// latest-wins mailbox is for, but never the keyframes' extremes for long enough to miss them).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <functional>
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

bool allBelow(const Targets& t, float limit) {
  return std::all_of(t.begin(), t.end(), [limit](float v) { return v < limit; });
}

// Index of the first message from `from` on satisfying `match`, or -1.
long find(const std::vector<sign_hand::MotorCommand>& msgs, std::size_t from,
          const std::function<bool(const Targets&)>& match) {
  for (std::size_t i = from; i < msgs.size(); ++i)
    if (match(msgs[i].targets)) return static_cast<long>(i);
  return -1;
}

class GestureTrajectories : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh;
    hand_pub_ = nh.advertise<sign_hand::Prediction>("/position_hand", 10);
    wrist_pub_ = nh.advertise<sign_hand::Prediction>("/position_wrist", 10);
    subs_.push_back(nh.subscribe("/hand_servo_emulator/received", 500, onHand));
    subs_.push_back(nh.subscribe("/wrist_servo_emulator/received", 500, onWrist));
    subs_.push_back(nh.subscribe("/hand_motor_node/commands_written", 500, onHandWritten));
  }
  static void TearDownTestSuite() {
    subs_.clear();
    hand_pub_.shutdown();
    wrist_pub_.shutdown();
  }
  void SetUp() override {
    ASSERT_TRUE(waitFor([] {
      return hand_pub_.getNumSubscribers() > 0 && wrist_pub_.getNumSubscribers() > 0 &&
             subs_[0].getNumPublishers() > 0 && subs_[1].getNumPublishers() > 0 &&
             subs_[2].getNumPublishers() > 0;
    }));
  }

  static void onHand(const sign_hand::MotorCommand::ConstPtr& m) { hand_.add(*m); }
  static void onWrist(const sign_hand::MotorCommand::ConstPtr& m) { wrist_.add(*m); }
  static void onHandWritten(const sign_hand::MotorCommand::ConstPtr& m) { hand_written_.add(*m); }

  static sign_hand::Prediction prediction(const std::string& label, std::uint8_t kind) {
    sign_hand::Prediction p;
    p.header.stamp = ros::Time::now();
    p.source_frame_id = ++frame_id_;
    p.label = label;
    p.confidence = 0.9f;
    p.kind = kind;
    return p;
  }

  // Puts a board at a known pose first, so the gesture's moves are its own.
  static void settle(ros::Publisher& pub, Topic& topic, const std::string& label,
                     const Targets& targets) {
    const std::size_t from = topic.size();
    pub.publish(prediction(label, sign_hand::Prediction::KIND_STATIC));
    const auto reached = [&](const Targets& t) { return same(t, targets); };
    ASSERT_TRUE(waitFor([&] { return find(topic.copy(), from, reached) >= 0; }))
        << "the board never reached '" << label << "'";
  }

  static ros::Publisher hand_pub_, wrist_pub_;
  static std::vector<ros::Subscriber> subs_;
  static Topic hand_, wrist_, hand_written_;
  static int frame_id_;
};

ros::Publisher GestureTrajectories::hand_pub_, GestureTrajectories::wrist_pub_;
std::vector<ros::Subscriber> GestureTrajectories::subs_;
Topic GestureTrajectories::hand_, GestureTrajectories::wrist_, GestureTrajectories::hand_written_;
int GestureTrajectories::frame_id_ = 500;

}  // namespace

TEST_F(GestureTrajectories, NoSwingsTheWristBothWaysAndGrabClosesAndOpensTheHand) {
  settle(wrist_pub_, wrist_, "5", {0.5f});
  settle(hand_pub_, hand_, "5", {1, 1, 1, 1, 1});
  const std::size_t wrist_from = wrist_.size();
  const std::size_t hand_from = hand_.size();
  const std::size_t written_from = hand_written_.size();
  sign_hand::Prediction grab = prediction("grab", sign_hand::Prediction::KIND_DYNAMIC);
  wrist_pub_.publish(prediction("no", sign_hand::Prediction::KIND_DYNAMIC));
  hand_pub_.publish(grab);

  // Wrist: below 0.1 (toward -45 deg), then above 0.9 (+45 deg), then back at 0.5 to stay.
  long low = -1, high = -1, end = -1;
  ASSERT_TRUE(waitFor([&] {
    const auto msgs = wrist_.copy();
    low = find(msgs, wrist_from, [](const Targets& t) { return t[0] < 0.1f; });
    if (low >= 0) high = find(msgs, low, [](const Targets& t) { return t[0] > 0.9f; });
    if (high >= 0) end = find(msgs, high, [](const Targets& t) { return same(t, {0.5f}); });
    return end >= 0;
  })) << "wrist: low "
      << low << ", high " << high << ", end " << end;
  // The hand: near closed, then fully open again.
  long closed = -1, open = -1;
  ASSERT_TRUE(waitFor([&] {
    const auto msgs = hand_.copy();
    closed = find(msgs, hand_from, [](const Targets& t) { return allBelow(t, 0.05f); });
    if (closed >= 0)
      open = find(msgs, closed, [](const Targets& t) { return same(t, {1, 1, 1, 1, 1}); });
    return open >= 0;
  })) << "hand: closed "
      << closed << ", open " << open;
  // In between the boards saw intermediate samples, not just the keyframes.
  const auto hand_msgs = hand_.copy();
  EXPECT_TRUE(std::any_of(
      hand_msgs.begin() + hand_from, hand_msgs.begin() + closed,
      [](const sign_hand::MotorCommand& m) { return m.targets[0] > 0.1f && m.targets[0] < 0.9f; }))
      << "the hand jumped from 5 to A: no interpolated sample reached the board";

  // Wait until the node has finished (its last write is the final keyframe), then check what
  // it reported: every write of the gesture is labelled with it and carries its provenance.
  ASSERT_TRUE(waitFor([&] {
    const auto w = hand_written_.copy();
    return w.size() > written_from && w.back().label == "grab" &&
           same(w.back().targets, {1, 1, 1, 1, 1});
  }));
  const auto written = hand_written_.copy();
  std::size_t gesture_writes = 0;
  for (std::size_t i = written_from; i < written.size(); ++i) {
    if (written[i].label != "grab") continue;
    ++gesture_writes;
    EXPECT_EQ(written[i].source_frame_id, grab.source_frame_id);
    EXPECT_DOUBLE_EQ(written[i].source_stamp.toSec(), grab.header.stamp.toSec());
  }
  EXPECT_GE(gesture_writes, 3u);
  // And the wrist stays where "no" ended.
  const auto wrist_msgs = wrist_.copy();
  EXPECT_TRUE(same(wrist_msgs.back().targets, {0.5f}));
}

TEST_F(GestureTrajectories, AStaticLabelMidGestureInterruptsItCleanly) {
  settle(hand_pub_, hand_, "5", {1, 1, 1, 1, 1});
  const std::size_t from = hand_.size();
  hand_pub_.publish(prediction("grab", sign_hand::Prediction::KIND_DYNAMIC));
  // Mid-gesture: the fingers are on their way down (grab closes over 0.9 s, holds, reopens).
  ASSERT_TRUE(waitFor([&] {
    return find(hand_.copy(), from, [](const Targets& t) { return t[1] < 0.8f; }) >= 0;
  })) << "grab never started closing the hand";
  hand_pub_.publish(prediction("1", sign_hand::Prediction::KIND_STATIC));
  const Targets one{0, 1, 0, 0, 0};
  long first_one = -1;
  ASSERT_TRUE(waitFor([&] {
    first_one = find(hand_.copy(), from, [&](const Targets& t) { return same(t, one); });
    return first_one >= 0;
  })) << "the hand never showed '1'";
  // Longer than what was left of grab (2.4 s in all): had any sample of it outlived the
  // interruption, it would have reached the board by now. Heartbeats and reconnects re-send
  // the current target, which is "1" throughout.
  ros::WallDuration(3.0).sleep();
  const auto msgs = hand_.copy();
  for (std::size_t i = static_cast<std::size_t>(first_one); i < msgs.size(); ++i)
    EXPECT_TRUE(same(msgs[i].targets, one)) << "a stale grab sample after '1' at " << i;
  EXPECT_TRUE(same(msgs.back().targets, one));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "gesture_trajectories_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
