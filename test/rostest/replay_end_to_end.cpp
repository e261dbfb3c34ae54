// End to end on a bundled recording: bag -> leap_motion_node -> classifier_node ->
// hand/wrist_motor_node -> serial -> servo emulators. The postures signed in the bag must come
// out in order, and the emulated board must receive the matching finger and wrist commands.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include "command_topics.h"
#include "sign_hand/GroundTruth.h"
#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/eval/session_score.h"

namespace {

struct Observed {
  std::vector<sign_hand::eval::TruthSpan> truth;
  std::vector<sign_hand::Prediction> predictions;
  std::vector<sign_hand::MotorCommand> hand_written, wrist_written;
  std::vector<sign_hand::MotorCommand> hand_received, wrist_received;
  bool done = false;
};

Observed g;

void onTruth(const sign_hand::GroundTruth& m) {
  if (m.kind != sign_hand::GroundTruth::KIND_DYNAMIC)
    g.truth.push_back({m.first_frame_id, m.last_frame_id,
                       m.kind == sign_hand::GroundTruth::KIND_STATIC ? m.label : std::string()});
}
void onPrediction(const sign_hand::Prediction& m) { g.predictions.push_back(m); }
void onHandWritten(const sign_hand::MotorCommand& m) { g.hand_written.push_back(m); }
void onWristWritten(const sign_hand::MotorCommand& m) { g.wrist_written.push_back(m); }
void onHandReceived(const sign_hand::MotorCommand& m) { g.hand_received.push_back(m); }
void onWristReceived(const sign_hand::MotorCommand& m) { g.wrist_received.push_back(m); }
void onDone(const std_msgs::Bool& m) { g.done = g.done || m.data; }

std::string str(const std::vector<float>& v) {
  std::string s;
  for (float x : v) s += std::to_string(x) + " ";
  return s;
}

// The motor commands a board received, in order, without repeats (retransmissions and the
// re-send after enabling repeat a target).
std::vector<std::vector<float>> distinctTargets(const std::vector<sign_hand::MotorCommand>& cmds) {
  std::vector<std::vector<float>> out;
  for (const auto& c : cmds) {
    if (c.targets.empty()) continue;
    if (out.empty() || !sign_hand_test::same(out.back(), c.targets)) out.push_back(c.targets);
  }
  return out;
}

// Is `sub` a subsequence of `seq`?
bool inOrder(const std::vector<std::vector<float>>& sub,
             const std::vector<std::vector<float>>& seq) {
  std::size_t j = 0;
  for (const auto& s : seq)
    if (j < sub.size() && sign_hand_test::same(sub[j], s)) ++j;
  return j == sub.size();
}

TEST(ReplayEndToEnd, PosturesComeOutInOrderAndReachTheBoard) {
  ros::NodeHandle nh, pnh("~");
  const double timeout = pnh.param("timeout", 240.0);
  const double min_accuracy = pnh.param("min_accuracy_percent", 100.0);
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe("ground_truth", 100, onTruth));
  subs.push_back(nh.subscribe("position_hand", 100, onPrediction));
  subs.push_back(nh.subscribe(
      pnh.param<std::string>("hand_written_topic", "/hand_motor_node/commands_written"), 500,
      onHandWritten));
  subs.push_back(nh.subscribe(
      pnh.param<std::string>("wrist_written_topic", "/wrist_motor_node/commands_written"), 500,
      onWristWritten));
  subs.push_back(
      nh.subscribe(pnh.param<std::string>("hand_received_topic", "/hand_servo_emulator/received"),
                   500, onHandReceived));
  subs.push_back(
      nh.subscribe(pnh.param<std::string>("wrist_received_topic", "/wrist_servo_emulator/received"),
                   500, onWristReceived));
  subs.push_back(nh.subscribe("/leap_motion/replay_done", 1, onDone));

  ASSERT_TRUE(sign_hand_test::spinUntil([] { return g.done; }, timeout))
      << "the replay did not finish within " << timeout << " s";
  // Let the last commands travel through the motor nodes and the emulators.
  sign_hand_test::spinFor(2.0);

  std::vector<sign_hand::eval::RecognitionEvent> events;
  for (const auto& p : g.predictions)
    events.push_back({p.source_frame_id, p.label, static_cast<bool>(p.rejected)});
  const sign_hand::eval::SessionScore s = sign_hand::eval::scoreSession(g.truth, events);
  ASSERT_GT(s.spans, 0) << "no ground truth arrived";
  std::string expected, recognised;
  for (const auto& l : s.expected) expected += l + " ";
  for (const auto& l : s.recognised) recognised += l + " ";
  EXPECT_GE(s.accuracyPercent(), min_accuracy)
      << "expected:   " << expected << "\nrecognised: " << recognised;
  if (min_accuracy >= 100.0) {
    EXPECT_EQ(s.expected, s.recognised);
  }
  EXPECT_EQ(s.spurious, 0);

  // Every accepted posture was written for both motors, with its label...
  std::map<std::int64_t, sign_hand::MotorCommand> hand_by_frame, wrist_by_frame;
  for (const auto& c : g.hand_written) hand_by_frame.emplace(c.source_frame_id, c);
  for (const auto& c : g.wrist_written) wrist_by_frame.emplace(c.source_frame_id, c);
  std::vector<std::vector<float>> hand_expected, wrist_expected;
  for (const auto& p : g.predictions) {
    if (p.rejected) continue;
    auto h = hand_by_frame.find(p.source_frame_id);
    auto w = wrist_by_frame.find(p.source_frame_id);
    ASSERT_NE(h, hand_by_frame.end()) << "no hand command written for posture " << p.label;
    ASSERT_NE(w, wrist_by_frame.end()) << "no wrist command written for posture " << p.label;
    EXPECT_EQ(h->second.label, p.label);
    ASSERT_EQ(h->second.targets.size(), 5u);
    ASSERT_EQ(w->second.targets.size(), 1u);
    // ...with the thesis' own examples (3.2: digit 1 -> [0,1,0,0,0], wrist 0.5; 4.1.1: C at
    // +45 deg, X at -45 deg).
    if (p.label == "1") {
      EXPECT_TRUE(sign_hand_test::same(h->second.targets, {0, 1, 0, 0, 0}))
          << str(h->second.targets);
      EXPECT_TRUE(sign_hand_test::same(w->second.targets, {0.5f})) << str(w->second.targets);
    }
    if (p.label == "C") {
      EXPECT_TRUE(sign_hand_test::same(w->second.targets, {1.0f})) << str(w->second.targets);
    }
    if (p.label == "X") {
      EXPECT_TRUE(sign_hand_test::same(w->second.targets, {0.0f})) << str(w->second.targets);
    }
    hand_expected.push_back(h->second.targets);
    wrist_expected.push_back(w->second.targets);
  }
  // ...and the emulated boards received those commands, in that order.
  auto dedup = [](std::vector<std::vector<float>> v) {
    std::vector<std::vector<float>> out;
    for (auto& x : v)
      if (out.empty() || !sign_hand_test::same(out.back(), x)) out.push_back(x);
    return out;
  };
  EXPECT_TRUE(inOrder(dedup(hand_expected), distinctTargets(g.hand_received)))
      << g.hand_received.size() << " hand frames received";
  EXPECT_TRUE(inOrder(dedup(wrist_expected), distinctTargets(g.wrist_received)))
      << g.wrist_received.size() << " wrist frames received";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "replay_end_to_end");
  return RUN_ALL_TESTS();
}
