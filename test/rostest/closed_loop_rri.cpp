// Closed-loop RRI test: robot A's commands for its sequence (the pose table it performs,
// config/poses.yaml) against what robot B's boards received from its motor nodes, in order.
// Only the deadline is timed; the comparison is exact at the wire's resolution.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <sstream>
#include <string>
#include <vector>

#include "command_topics.h"
#include "sign_hand/GroundTruth.h"
#include "sign_hand/MotorCommand.h"
#include "sign_hand/actuate/pose_file.h"

namespace {

using sign_hand_test::same;
using sign_hand_test::Targets;
using sign_hand_test::Topic;
using sign_hand_test::waitFor;

Topic g_hand_written, g_wrist_written, g_hand_received, g_wrist_received;
std::atomic<bool> g_done{false};
std::mutex g_truth_mutex;
std::vector<std::string> g_performed;  // labels robot A held, from /ground_truth

void onHandWritten(const sign_hand::MotorCommand::ConstPtr& m) { g_hand_written.add(*m); }
void onWristWritten(const sign_hand::MotorCommand::ConstPtr& m) { g_wrist_written.add(*m); }
void onHandReceived(const sign_hand::MotorCommand::ConstPtr& m) { g_hand_received.add(*m); }
void onWristReceived(const sign_hand::MotorCommand::ConstPtr& m) { g_wrist_received.add(*m); }
void onDone(const std_msgs::Bool::ConstPtr& m) { g_done = m->data; }
void onTruth(const sign_hand::GroundTruth::ConstPtr& m) {
  if (m->kind != sign_hand::GroundTruth::KIND_STATIC) return;
  std::lock_guard<std::mutex> lock(g_truth_mutex);
  g_performed.push_back(m->label);
}

Targets toTargets(const std::vector<double>& v) { return Targets(v.begin(), v.end()); }

// One entry per command: a retransmission repeats the sequence number.
std::vector<sign_hand::MotorCommand> distinct(const std::vector<sign_hand::MotorCommand>& all) {
  std::vector<sign_hand::MotorCommand> out;
  for (const auto& m : all)
    if (out.empty() || out.back().sequence != m.sequence) out.push_back(m);
  return out;
}

std::string describe(const std::vector<sign_hand::MotorCommand>& cmds) {
  std::ostringstream ss;
  for (const auto& c : cmds) {
    ss << " " << (c.label.empty() ? "?" : c.label) << "[";
    for (float t : c.targets) ss << " " << t;
    ss << " ]";
  }
  return ss.str();
}

TEST(ClosedLoopRri, RobotBsCommandsAreRobotAsInOrder) {
  ros::NodeHandle nh, pnh("~");
  std::string sequence_text, poses_path;
  ASSERT_TRUE(pnh.getParam("sequence", sequence_text));
  ASSERT_TRUE(pnh.getParam("poses", poses_path));
  const double timeout = pnh.param("timeout", 150.0);
  std::vector<std::string> sequence;
  std::istringstream in(sequence_text);
  for (std::string l; in >> l;) sequence.push_back(l);
  ASSERT_FALSE(sequence.empty());
  const sign_hand::actuate::PoseFile poses = sign_hand::actuate::readPoseFile(poses_path);

  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe("/hand_motor_node/commands_written", 100, onHandWritten));
  subs.push_back(nh.subscribe("/wrist_motor_node/commands_written", 100, onWristWritten));
  subs.push_back(nh.subscribe("/hand_servo_emulator/received", 100, onHandReceived));
  subs.push_back(nh.subscribe("/wrist_servo_emulator/received", 100, onWristReceived));
  subs.push_back(nh.subscribe("/ground_truth", 100, onTruth));
  subs.push_back(nh.subscribe("/leap_motion/replay_done", 1, onDone));

  // Robot A signs once everything is up (leap_motion waits for the classifier); the session
  // ends with replay_done. Then give the last command time to reach the board.
  ASSERT_TRUE(waitFor([] { return g_done.load(); }, timeout)) << "robot A's session did not end";
  const std::size_t want = sequence.size();
  waitFor([&] { return distinct(g_hand_received.copy()).size() >= want; }, 10.0);

  {
    std::lock_guard<std::mutex> lock(g_truth_mutex);
    EXPECT_EQ(g_performed, sequence) << "robot A did not perform the requested sequence";
  }
  const auto hand_written = distinct(g_hand_written.copy());
  const auto hand_received = distinct(g_hand_received.copy());
  const auto wrist_written = distinct(g_wrist_written.copy());
  ASSERT_EQ(hand_written.size(), want) << "robot B's hand commands:" << describe(hand_written);
  ASSERT_EQ(wrist_written.size(), want) << "robot B's wrist commands:" << describe(wrist_written);
  ASSERT_EQ(hand_received.size(), want) << "robot B's hand board got:" << describe(hand_received);
  for (std::size_t i = 0; i < want; ++i) {
    const std::string& label = sequence[i];
    const Targets a_hand = toTargets(poses.hand.at(label));
    const Targets a_wrist = toTargets(poses.wrist.at(label));
    EXPECT_EQ(hand_written[i].label, label) << "command " << i;
    EXPECT_TRUE(same(hand_written[i].targets, a_hand))
        << "hand command " << i << " for " << label << ":" << describe({hand_written[i]});
    EXPECT_TRUE(same(hand_received[i].targets, a_hand))
        << "hand board, command " << i << " for " << label;
    EXPECT_TRUE(same(wrist_written[i].targets, a_wrist))
        << "wrist command " << i << " for " << label << ":" << describe({wrist_written[i]});
    EXPECT_TRUE(hand_written[i].acknowledged);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "closed_loop_rri_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
