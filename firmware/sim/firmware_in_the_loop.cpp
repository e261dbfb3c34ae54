// Firmware in the loop (firmware_in_the_loop.test): bag -> leap_motion_node -> classifier ->
// hand/wrist_motor_node -> pty -> the real firmware on simavr -> pulses measured on its pins.
//   1. Every posture the motor nodes wrote and the boards acknowledged shows, once the slew has
//      settled, the pulse widths config/poses.yaml gives through the default calibration
//      (1000 us = 0, 2000 us = 1), within one timer tick (0.5 us).
//   2. Garbage injected into the hand board's receiver: the next command still arrives.
//   3. The hand board is reset mid-run: its pulses stop (torque off at boot) and come back at the
//      same widths without a new command (the node's heartbeat notices and resynchronises).
//   4. The wrist board's line is cut: within the link timeout plus the slew to rest the wrist is
//      at rest (1500 us) and then not driven; when the line returns the node restores it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <ros/package.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt32.h>

#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/ServoPulses.h"
#include "sign_hand/actuate/pose_file.h"

namespace {

constexpr double kTickUs = 0.5;

struct Observed {
  std::vector<sign_hand::MotorCommand> hand_written, wrist_written;
  std::vector<sign_hand::ServoPulses> hand_pulses, wrist_pulses;
  bool done = false;
};
Observed g;

void onHandWritten(const sign_hand::MotorCommand& m) { g.hand_written.push_back(m); }
void onWristWritten(const sign_hand::MotorCommand& m) { g.wrist_written.push_back(m); }
void onHandPulses(const sign_hand::ServoPulses& m) { g.hand_pulses.push_back(m); }
void onWristPulses(const sign_hand::ServoPulses& m) { g.wrist_pulses.push_back(m); }
void onDone(const std_msgs::Bool& m) { g.done = g.done || m.data; }

double expectedUs(double target) { return 1000.0 + 1000.0 * target; }

// The pose table the motor node read: the file its ~poses_file names (launch/motors.launch).
std::map<std::string, std::vector<double>> poseTable(const std::string& node,
                                                     sign_hand::actuate::JointGroup group) {
  std::string path;
  if (!ros::param::get(node + "/poses_file", path) || path.empty())
    path = ros::package::getPath("sign_hand") + "/config/poses.yaml";
  return sign_hand::actuate::readPoseFile(path).group(group);
}

void spinFor(double seconds) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < until) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
}

bool matches(const sign_hand::ServoPulses& p, const std::vector<double>& targets) {
  if (p.width_us.size() != targets.size()) return false;
  for (std::size_t c = 0; c < targets.size(); ++c)
    if (!p.driven[c] || std::fabs(p.width_us[c] - expectedUs(targets[c])) > kTickUs) return false;
  return true;
}

// Waits until the newest pulses match; returns the seconds it took, or -1.
double waitForPulses(const std::vector<sign_hand::ServoPulses>& pulses,
                     const std::vector<double>& targets, double timeout) {
  const ros::WallTime start = ros::WallTime::now();
  while (ros::ok() && (ros::WallTime::now() - start).toSec() < timeout) {
    ros::spinOnce();
    if (!pulses.empty() && matches(pulses.back(), targets))
      return (ros::WallTime::now() - start).toSec();
    ros::WallDuration(0.005).sleep();
  }
  return -1;
}

// For each acknowledged posture command, the settled pulses before the next command.
void checkPostures(const std::vector<sign_hand::MotorCommand>& written,
                   const std::vector<sign_hand::ServoPulses>& pulses,
                   const std::map<std::string, std::vector<double>>& table, const char* what) {
  int verified = 0, postures = 0;
  for (std::size_t i = 0; i < written.size(); ++i) {
    const auto& cmd = written[i];
    if (cmd.label.empty() || !cmd.acknowledged) continue;
    ++postures;
    const ros::Time from = cmd.header.stamp;
    const ros::Time to = i + 1 < written.size() ? written[i + 1].header.stamp : ros::Time::now();
    auto pose = table.find(cmd.label);
    ASSERT_NE(pose, table.end()) << what << ": label " << cmd.label << " not in the pose table";
    // The last message of the window that equals its two predecessors: the slew has settled.
    const sign_hand::ServoPulses* settled = nullptr;
    for (std::size_t k = 2; k < pulses.size(); ++k) {
      if (pulses[k].header.stamp < from || pulses[k].header.stamp >= to) continue;
      if (pulses[k].width_cycles == pulses[k - 1].width_cycles &&
          pulses[k].width_cycles == pulses[k - 2].width_cycles &&
          pulses[k - 2].header.stamp >= from)
        settled = &pulses[k];
    }
    if (!settled) continue;  // too short to settle (the node sends the next posture first)
    ++verified;
    for (std::size_t c = 0; c < pose->second.size(); ++c) {
      ASSERT_LT(c, settled->width_us.size());
      EXPECT_TRUE(settled->driven[c])
          << what << " " << cmd.label << " channel " << c << " not driven";
      EXPECT_NEAR(settled->width_us[c], expectedUs(pose->second[c]), kTickUs)
          << what << " posture " << cmd.label << " channel " << c;
      EXPECT_NEAR(cmd.targets[c], pose->second[c], 1e-4) << what << " " << cmd.label;
    }
  }
  EXPECT_GT(postures, 5) << what;
  EXPECT_GE(verified, postures - 1) << what << ": postures whose pulses settled";
  std::printf("[firmware_in_the_loop] %s: %d of %d postures checked on the pins\n", what, verified,
              postures);
}

TEST(FirmwareInTheLoop, PosturesOnThePinsAndFaults) {
  ros::NodeHandle nh, pnh("~");
  const double timeout = pnh.param("timeout", 120.0);
  const double link_timeout = pnh.param("link_timeout", 3.0);
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe("/hand_motor_node/commands_written", 500, onHandWritten));
  subs.push_back(nh.subscribe("/wrist_motor_node/commands_written", 500, onWristWritten));
  subs.push_back(nh.subscribe("/hand_board/pulses", 10000, onHandPulses));
  subs.push_back(nh.subscribe("/wrist_board/pulses", 10000, onWristPulses));
  subs.push_back(nh.subscribe("/leap_motion/replay_done", 1, onDone));
  ros::Publisher hand_pub = nh.advertise<sign_hand::Prediction>("/position_hand", 1);
  ros::Publisher wrist_pub = nh.advertise<sign_hand::Prediction>("/position_wrist", 1);
  ros::Publisher garbage_pub = nh.advertise<std_msgs::UInt32>("/hand_board/inject_garbage", 1);
  ros::Publisher reset_pub = nh.advertise<std_msgs::Empty>("/hand_board/reset", 1);
  ros::Publisher cut_pub = nh.advertise<std_msgs::Float64>("/wrist_board/cut_link", 1);

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && !g.done && ros::WallTime::now() < deadline) spinFor(0.02);
  ASSERT_TRUE(g.done) << "the replay did not finish within " << timeout << " s";
  spinFor(1.5);  // the last posture settles

  // 1. The recording's postures, on the pins.
  checkPostures(g.hand_written, g.hand_pulses,
                poseTable("/hand_motor_node", sign_hand::actuate::JointGroup::kHand), "hand");
  checkPostures(g.wrist_written, g.wrist_pulses,
                poseTable("/wrist_motor_node", sign_hand::actuate::JointGroup::kWrist), "wrist");

  auto manual = [](const std::vector<double>& t) {
    sign_hand::Prediction p;
    p.header.stamp = ros::Time::now();
    p.kind = sign_hand::Prediction::KIND_MANUAL;
    p.targets.assign(t.begin(), t.end());
    return p;
  };
  // 2. Garbage on the line, then a command.
  std_msgs::UInt32 n;
  n.data = 400;
  garbage_pub.publish(n);
  spinFor(0.2);
  const std::vector<double> hand_target = {0.2, 0.4, 0.6, 0.8, 1.0};
  hand_pub.publish(manual(hand_target));
  EXPECT_GE(waitForPulses(g.hand_pulses, hand_target, 3.0), 0) << "no recovery from garbage";

  // 3. Reset mid-run: torque off, then the node resynchronises by itself.
  reset_pub.publish(std_msgs::Empty());
  bool stopped = false;
  const ros::WallTime reset_at = ros::WallTime::now();
  while (!stopped && (ros::WallTime::now() - reset_at).toSec() < 1.0) {
    spinFor(0.01);
    stopped = !g.hand_pulses.empty() && !g.hand_pulses.back().driven[0];
  }
  EXPECT_TRUE(stopped) << "the reset board kept driving";
  const double back = waitForPulses(g.hand_pulses, hand_target, 6.0);
  EXPECT_GE(back, 0) << "the node did not restore the hand after the board reset";
  std::printf("[firmware_in_the_loop] hand board reset: pose restored %.2f s later\n",
              (ros::WallTime::now() - reset_at).toSec());

  // 4. Cut line: rest within the link timeout plus the slew, then no torque; restored after.
  wrist_pub.publish(manual({1.0}));
  ASSERT_GE(waitForPulses(g.wrist_pulses, {1.0}, 3.0), 0);
  spinFor(0.1);
  std_msgs::Float64 cut;
  cut.data = 5.0;
  cut_pub.publish(cut);
  const ros::WallTime cut_at = ros::WallTime::now();
  const std::size_t first = g.wrist_pulses.size();
  double released = -1;
  while (released < 0 && (ros::WallTime::now() - cut_at).toSec() < link_timeout + 2.0) {
    spinFor(0.01);
    if (!g.wrist_pulses.empty() && !g.wrist_pulses.back().driven[0])
      released = (ros::WallTime::now() - cut_at).toSec();
  }
  ASSERT_GE(released, 0) << "the wrist was still driven " << link_timeout + 2.0
                         << " s after the cut";
  const double slew_s = 500.0 / 2000.0;  // 2000 -> 1500 us at the default 2000 us/s
  EXPECT_LT(released, link_timeout + slew_s + 0.3);
  // The board counts from the last frame it got, up to one heartbeat (1 s) before the cut.
  EXPECT_GT(released, link_timeout - 1.2);
  float last_driven = 0;
  for (std::size_t k = first; k < g.wrist_pulses.size(); ++k)
    if (g.wrist_pulses[k].driven[0]) last_driven = g.wrist_pulses[k].width_us[0];
  EXPECT_NEAR(last_driven, 1500.0, kTickUs) << "the last pulse before torque off is the rest pose";
  std::printf(
      "[firmware_in_the_loop] wrist line cut: at rest and released %.2f s later (timeout %.1f s)\n",
      released, link_timeout);
  const double restored = waitForPulses(g.wrist_pulses, {1.0}, cut.data + 6.0);
  EXPECT_GE(restored, 0) << "the node did not restore the wrist after the line came back";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "firmware_in_the_loop");
  return RUN_ALL_TESTS();
}
