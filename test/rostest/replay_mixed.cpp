// End to end on the mixed recording: bag -> leap_motion_node (/hand_data_static and
// /hand_data_dynamic) -> classifier_node (SVM postures, continuous ND-DTW gesture spotting,
// arbitration) -> hand/wrist_motor_node -> serial -> servo emulators.
//   - every gesture of the recording is reported once, in order, over its own frames;
//   - every held posture is reported with its label, in order;
//   - each gesture reached the boards as a movement (a trajectory of many targets, received in
//     the order written), and the rotation gestures swung the wrist to -45 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include "command_topics.h"
#include "sign_hand/GroundTruth.h"
#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/eval/gesture_spotting_score.h"
#include "sign_hand/eval/session_score.h"

namespace {

struct Observed {
  std::vector<sign_hand::eval::TruthSpan> truth;  // postures ("" elsewhere)
  std::vector<sign_hand::eval::FrameSpan> gesture_truth;
  std::vector<sign_hand::Prediction> predictions;
  bool done = false;
};

Observed g;
sign_hand_test::Topic hand_written, wrist_written, hand_received, wrist_received;

void onTruth(const sign_hand::GroundTruth& m) {
  g.truth.push_back({m.first_frame_id, m.last_frame_id,
                     m.kind == sign_hand::GroundTruth::KIND_STATIC ? m.label : std::string()});
  if (m.kind == sign_hand::GroundTruth::KIND_DYNAMIC)
    g.gesture_truth.push_back({m.first_frame_id, m.last_frame_id, m.label});
}
void onPrediction(const sign_hand::Prediction& m) { g.predictions.push_back(m); }
void onDone(const std_msgs::Bool& m) { g.done = g.done || m.data; }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + " ";
  return s;
}

// Targets in order, without consecutive repeats (retransmissions repeat a frame).
std::vector<std::vector<float>> distinct(const std::vector<sign_hand::MotorCommand>& cmds) {
  std::vector<std::vector<float>> out;
  for (const auto& c : cmds)
    if (!c.targets.empty() && (out.empty() || !sign_hand_test::same(out.back(), c.targets)))
      out.push_back(c.targets);
  return out;
}

bool isSubsequence(const std::vector<std::vector<float>>& sub,
                   const std::vector<std::vector<float>>& seq) {
  std::size_t j = 0;
  for (const auto& s : seq)
    if (j < sub.size() && sign_hand_test::same(sub[j], s)) ++j;
  return j == sub.size();
}

const std::set<std::string> kRotationGestures = {"no", "good", "ok", "L", "love"};

TEST(ReplayMixed, PosturesAndGesturesComeOutInOrderAndTheBoardsPlayTheTrajectories) {
  ros::NodeHandle nh, pnh("~");
  const double timeout = pnh.param("timeout", 250.0);
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe("ground_truth", 200, onTruth));
  subs.push_back(nh.subscribe("position_hand", 200, onPrediction));
  subs.push_back(nh.subscribe<sign_hand::MotorCommand>(
      "/hand_motor_node/commands_written", 5000,
      boost::function<void(const sign_hand::MotorCommand::ConstPtr&)>(
          [](const sign_hand::MotorCommand::ConstPtr& m) { hand_written.add(*m); })));
  subs.push_back(nh.subscribe<sign_hand::MotorCommand>(
      "/wrist_motor_node/commands_written", 5000,
      boost::function<void(const sign_hand::MotorCommand::ConstPtr&)>(
          [](const sign_hand::MotorCommand::ConstPtr& m) { wrist_written.add(*m); })));
  subs.push_back(nh.subscribe<sign_hand::MotorCommand>(
      "/hand_servo_emulator/received", 5000,
      boost::function<void(const sign_hand::MotorCommand::ConstPtr&)>(
          [](const sign_hand::MotorCommand::ConstPtr& m) { hand_received.add(*m); })));
  subs.push_back(nh.subscribe<sign_hand::MotorCommand>(
      "/wrist_servo_emulator/received", 5000,
      boost::function<void(const sign_hand::MotorCommand::ConstPtr&)>(
          [](const sign_hand::MotorCommand::ConstPtr& m) { wrist_received.add(*m); })));
  subs.push_back(nh.subscribe("/leap_motion/replay_done", 1, onDone));

  ASSERT_TRUE(sign_hand_test::spinUntil([] { return g.done; }, timeout))
      << "the replay did not finish within " << timeout << " s";
  // The classifier flushes what waits; the last trajectory plays for up to ~3 s.
  sign_hand_test::spinFor(5.0);
  ASSERT_FALSE(g.gesture_truth.empty()) << "no gesture ground truth arrived";

  // Gestures: each once, in order, over its own frames.
  std::vector<sign_hand::eval::FrameSpan> gestures;
  std::vector<sign_hand::eval::RecognitionEvent> postures;
  for (const auto& p : g.predictions) {
    if (p.kind == sign_hand::Prediction::KIND_DYNAMIC) {
      EXPECT_FALSE(p.rejected);
      EXPECT_LT(p.first_frame_id, p.last_frame_id);
      EXPECT_GE(p.source_frame_id, p.last_frame_id);  // reported after the gesture's last frame
      gestures.push_back({p.first_frame_id, p.last_frame_id, p.label});
    } else {
      postures.push_back({p.source_frame_id, p.label, static_cast<bool>(p.rejected)});
    }
  }
  const sign_hand::eval::SpottingScore gs =
      sign_hand::eval::scoreSpotting(g.gesture_truth, gestures);
  EXPECT_EQ(gs.correct, gs.spans) << "expected: " << join(gs.expected)
                                  << "\nreported: " << join(gs.recognised);
  EXPECT_EQ(gs.recognised, gs.expected);
  EXPECT_EQ(gs.false_alarms, 0);
  EXPECT_EQ(gs.duplicates, 0);

  // Postures: every held posture, with its label, in order, and nothing else: no handshape
  // seen in passing (a transition, the open hand a gesture starts from, a gesture's held
  // handshape) comes out as a posture.
  const sign_hand::eval::SessionScore ps = sign_hand::eval::scoreSession(g.truth, postures);
  EXPECT_EQ(ps.correct, ps.spans) << "expected: " << join(ps.expected)
                                  << "\nrecognised: " << join(ps.recognised);
  EXPECT_EQ(ps.recognised, ps.expected);
  EXPECT_EQ(ps.spurious, 0) << "recognised: " << join(ps.recognised);
  std::vector<std::string> inside;
  for (const auto& e : postures)
    for (const auto& r : gestures)
      if (!e.rejected && e.source_frame_id >= r.first_frame_id &&
          e.source_frame_id <= r.last_frame_id)
        inside.push_back(e.label + " in " + r.label);
  EXPECT_TRUE(inside.empty()) << "postures published inside reported gestures: " << join(inside);

  // The serial port: every posture command the hand board received comes from a frame of a
  // held posture (none from a transition or a gesture).
  {
    std::set<std::int64_t> gesture_sources;
    for (const auto& p : g.predictions)
      if (p.kind == sign_hand::Prediction::KIND_DYNAMIC) gesture_sources.insert(p.source_frame_id);
    int posture_commands = 0;
    for (const auto& c : hand_written.copy()) {
      if (c.source_frame_id < 0 || gesture_sources.count(c.source_frame_id)) continue;
      ++posture_commands;
      bool held = false;
      for (const auto& t : g.truth)
        held = held || (!t.label.empty() && c.source_frame_id >= t.first_frame_id &&
                        c.source_frame_id <= t.last_frame_id);
      EXPECT_TRUE(held) << "a posture command from frame " << c.source_frame_id
                        << " (not a held posture) reached the board";
    }
    EXPECT_GE(posture_commands, ps.spans);
  }

  // The boards: each gesture played as a movement and received in the order written.
  const auto hw = hand_written.copy(), ww = wrist_written.copy();
  for (const auto& p : g.predictions) {
    if (p.kind != sign_hand::Prediction::KIND_DYNAMIC) continue;
    std::vector<sign_hand::MotorCommand> hand_of, wrist_of;
    for (const auto& c : hw)
      if (c.source_frame_id == p.source_frame_id) hand_of.push_back(c);
    for (const auto& c : ww)
      if (c.source_frame_id == p.source_frame_id) wrist_of.push_back(c);
    // The moving part plays a trajectory (many targets), not a single pose: the fingers for
    // grab/click/one/four/come, the wrist (the handshape held) for the rotation gestures.
    const bool rotation = kRotationGestures.count(p.label) > 0;
    EXPECT_GE(distinct(rotation ? wrist_of : hand_of).size(), 10u)
        << "gesture " << p.label << ": no trajectory";
    EXPECT_GE(distinct(hand_of).size(), 1u)
        << "gesture " << p.label << ": nothing written for the hand";
    EXPECT_GE(distinct(wrist_of).size(), 1u)
        << "gesture " << p.label << ": nothing written for the wrist";
    if (rotation) {
      float lo = 1.0f;
      for (const auto& c : wrist_of) lo = std::min(lo, c.targets.at(0));
      EXPECT_LE(lo, 0.05f) << "gesture " << p.label << ": the wrist did not swing to -45 deg";
    }
  }
  EXPECT_TRUE(isSubsequence(distinct(hw), distinct(hand_received.copy())))
      << hw.size() << " hand commands written, " << hand_received.size() << " received";
  EXPECT_TRUE(isSubsequence(distinct(ww), distinct(wrist_received.copy())))
      << ww.size() << " wrist commands written, " << wrist_received.size() << " received";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "replay_mixed");
  return RUN_ALL_TESTS();
}
