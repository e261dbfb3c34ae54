// servo_emulator: stands in for a servo microcontroller on a pseudo-terminal, so the motor
// nodes can run (demo, rostests) without the robot. The pty slave is symlinked at ~link; point
// a motor node's ~port there. The board itself (protocol responder, state, fault injection) is
// sign_hand::actuate::ServoEmulator; this is only its ROS face.
//
//   params  ~kind            hand | wrist (default hand): which board to be
//           ~link            symlink to create (default /tmp/sign_hand_servo_<kind>)
//           ~fail_after      hang up after this many accepted frames, 0 = never (default 0)
//           ~recreate_after  s until a new pty appears after a hang-up (default 1.0)
//   sub     ~silent          std_msgs/Bool: true = the board stops answering (every frame is
//                            dropped unread, as by a board that hung), false = it answers again
//   pub     ~received        sign_hand/MotorCommand, one per accepted set frame (targets the
//                            board now holds, acknowledged = true, header.stamp = receive time)
//           ~enabled         std_msgs/Bool, latched: torque state after each enable frame
//   stdout  one line per accepted set/enable frame: "[servo_emulator hand] seq 12 fingers ..."
#include "sign_hand/actuate/servo_emulator.h"

#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <limits>
#include <string>

#include "sign_hand/MotorCommand.h"

namespace {

using sign_hand::actuate::BoardCommand;
using sign_hand::actuate::JointGroup;
using sign_hand::actuate::LogLevel;
using sign_hand::actuate::MessageType;

// Our own SIGINT handler so the final statistics are logged before ros::shutdown() (after it,
// rosconsole drops messages).
std::atomic<bool> g_stop_requested{false};
void requestStop(int) { g_stop_requested = true; }

void rosLog(LogLevel level, const std::string& message) {
  switch (level) {
    case LogLevel::kDebug:
      ROS_DEBUG("%s", message.c_str());
      break;
    case LogLevel::kInfo:
      ROS_INFO("%s", message.c_str());
      break;
    case LogLevel::kWarn:
      ROS_WARN("%s", message.c_str());
      break;
    case LogLevel::kError:
      ROS_ERROR("%s", message.c_str());
      break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "servo_emulator", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  ros::NodeHandle pnh("~");

  sign_hand::actuate::ServoEmulatorConfig config;
  const std::string kind = pnh.param<std::string>("kind", "hand");
  if (kind != "hand" && kind != "wrist") {
    ROS_FATAL("~kind must be 'hand' or 'wrist', not '%s'", kind.c_str());
    return 1;
  }
  config.group = kind == "hand" ? JointGroup::kHand : JointGroup::kWrist;
  config.link = pnh.param<std::string>("link", "/tmp/sign_hand_servo_" + kind);
  config.fail_after = pnh.param("fail_after", 0);
  config.recreate_after = pnh.param("recreate_after", 1.0);

  ros::Publisher received_pub = pnh.advertise<sign_hand::MotorCommand>("received", 50);
  ros::Publisher enabled_pub = pnh.advertise<std_msgs::Bool>("enabled", 1, /*latch=*/true);
  const std::string prefix = "[servo_emulator " + kind + "] ";

  sign_hand::actuate::ServoEmulator emulator(
      config,
      [&](const BoardCommand& c) {
        if (c.type == MessageType::kPing) return;  // heartbeats: not worth a line each
        std::printf("%s%s\n", prefix.c_str(), describeCommand(config.group, c).c_str());
        std::fflush(stdout);
        if (c.type == MessageType::kEnable) {
          std_msgs::Bool msg;
          msg.data = c.enabled;
          enabled_pub.publish(msg);
          return;
        }
        sign_hand::MotorCommand msg;
        msg.header.stamp = ros::Time::now();
        msg.source_frame_id = -1;  // the board cannot know
        msg.sequence = c.seq;
        msg.acknowledged = true;
        msg.enabled = c.enabled;
        msg.targets.assign(c.targets.begin(), c.targets.end());
        received_pub.publish(msg);
      },
      rosLog);

  std_msgs::Bool initial;  // a board boots with torque off
  initial.data = false;
  enabled_pub.publish(initial);

  std::string error;
  if (!emulator.start(error)) {
    ROS_FATAL("%s", error.c_str());
    return 1;
  }
  // Fault injection from tests: a board that goes silent while commands flow (issue 15).
  ros::Subscriber silent_sub =
      pnh.subscribe<std_msgs::Bool>("silent", 1, [&](const std_msgs::Bool::ConstPtr& m) {
        emulator.dropNextFrames(m->data ? std::numeric_limits<int>::max() : 0);
        ROS_WARN("%s%s", prefix.c_str(),
                 m->data ? "silent: dropping every frame" : "answering again");
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const std::string faults =
      config.fail_after > 0
          ? " (hangs up after every " + std::to_string(config.fail_after) + " frames)"
          : "";
  ROS_INFO("%semulating the %s board on %s%s", prefix.c_str(), kind.c_str(), config.link.c_str(),
           faults.c_str());
  while (ros::ok() && !g_stop_requested) ros::WallDuration(0.05).sleep();
  emulator.stop();
  const sign_hand::actuate::ServoBoardStats s = emulator.stats();
  ROS_INFO(
      "%saccepted %zu, nacked %zu (bad crc %zu, bad length %zu, unknown type %zu, "
      "disabled %zu, bad value %zu), garbage bytes %zu, ptys %d",
      prefix.c_str(), s.accepted, s.nacked, s.bad_crc, s.bad_length, s.unknown_type, s.disabled,
      s.bad_value, s.garbage_bytes, emulator.generation());
  ros::shutdown();
  return 0;
}
