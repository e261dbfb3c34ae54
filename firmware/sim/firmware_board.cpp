// firmware_board: a servo board for the motor nodes made of the real firmware image running on
// an emulated ATmega328P (simavr). Its USART0 is bridged to a pty whose slave is linked at
// ~link, so a motor node with ~port:=<link> talks to the firmware exactly as to the hardware;
// the servo pins' pulses are measured and published.
//
//   params  ~kind            hand | wrist (default hand): which image, how many servo pins
//           ~elf             the image (default: the build's firmware/sign_hand_<kind>.elf)
//           ~link            symlink to create (default /tmp/sign_hand_firmware_<kind>)
//   pub     ~pulses          sign_hand/ServoPulses, once per 20 ms servo frame
//   sub     ~reset           std_msgs/Empty: press the reset button (EEPROM survives)
//           ~cut_link        std_msgs/Float64: the line is dead for that many seconds
//           ~inject_garbage  std_msgs/UInt32: that many random bytes into the board's receiver
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt32.h>

#include <random>
#include <string>

#include "avr_board.h"
#include "pty_bridge.h"
#include "sign_hand/ServoPulses.h"
#include "sim_link.h"

namespace fs = sign_hand::firmware_sim;

int main(int argc, char** argv) {
  ros::init(argc, argv, "firmware_board");
  ros::NodeHandle pnh("~");
  const std::string kind = pnh.param<std::string>("kind", "hand");
  if (kind != "hand" && kind != "wrist") {
    ROS_FATAL("~kind must be 'hand' or 'wrist', not '%s'", kind.c_str());
    return 1;
  }
  const int channels = kind == "hand" ? 5 : 1;
  const std::string elf = pnh.param<std::string>("elf", fs::firmwareImage(kind));
  const std::string link = pnh.param<std::string>("link", "/tmp/sign_hand_firmware_" + kind);

  fs::AvrBoard board;
  std::string error;
  if (!board.load(elf, channels, error)) {
    ROS_FATAL("%s", error.c_str());
    return 1;
  }
  ros::Publisher pulses_pub = pnh.advertise<sign_hand::ServoPulses>("pulses", 100);
  fs::PtyBridge bridge(board, link);
  std::uint64_t next_publish = 0;
  const std::uint64_t frame_cycles = fs::AvrBoard::kFrequency / 50;
  bridge.onStep([&](fs::AvrBoard& b) {
    if (b.cycle() < next_publish) return;
    next_publish = b.cycle() + frame_cycles;
    sign_hand::ServoPulses msg;
    msg.header.stamp = ros::Time::now();
    msg.sim_time = b.seconds();
    for (int c = 0; c < b.channels(); ++c) {
      fs::Pulse p;
      const bool have = b.lastPulse(c, p);
      msg.width_cycles.push_back(have ? p.width() : 0);
      msg.width_us.push_back(have ? static_cast<float>(p.width() * 1e6 / fs::AvrBoard::kFrequency)
                                  : 0.f);
      msg.driven.push_back(have && b.cycle() - p.fall < frame_cycles + frame_cycles / 10);
    }
    pulses_pub.publish(msg);
  });
  std::mt19937 rng(std::random_device{}());
  ros::Subscriber reset_sub =
      pnh.subscribe<std_msgs::Empty>("reset", 1, [&](const std_msgs::EmptyConstPtr&) {
        ROS_WARN("[firmware_board %s] reset button (fault injection)", kind.c_str());
        bridge.pressReset();
      });
  ros::Subscriber cut_sub =
      pnh.subscribe<std_msgs::Float64>("cut_link", 1, [&](const std_msgs::Float64ConstPtr& m) {
        ROS_WARN("[firmware_board %s] line cut for %.2f s (fault injection)", kind.c_str(),
                 m->data);
        bridge.cutLink(m->data);
      });
  ros::Subscriber garbage_sub =
      pnh.subscribe<std_msgs::UInt32>("inject_garbage", 1, [&](const std_msgs::UInt32ConstPtr& m) {
        std::vector<std::uint8_t> bytes(m->data);
        std::uniform_int_distribution<int> byte(0, 255);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
        ROS_WARN("[firmware_board %s] %u garbage bytes into the receiver (fault injection)",
                 kind.c_str(), m->data);
        bridge.injectGarbage(std::move(bytes));
      });

  if (!bridge.start(error)) {
    ROS_FATAL("%s", error.c_str());
    return 1;
  }
  ROS_INFO("[firmware_board %s] %s on an emulated ATmega328P at 16 MHz, UART on %s linked at %s",
           kind.c_str(), elf.c_str(), bridge.slavePath().c_str(), link.c_str());
  ros::AsyncSpinner spinner(1);
  spinner.start();
  double worst_lag = 0;
  ros::WallRate rate(10);
  while (ros::ok() && !bridge.failed()) {
    worst_lag = std::max(worst_lag, bridge.lag());
    rate.sleep();
  }
  if (bridge.failed()) ROS_FATAL("[firmware_board %s] %s", kind.c_str(), bridge.failure().c_str());
  bridge.stop();
  ROS_INFO(
      "[firmware_board %s] stopped at %.1f s simulated; worst lag behind the wall clock %.1f ms",
      kind.c_str(), board.seconds(), worst_lag * 1e3);
  return bridge.failed() ? 1 : 0;
}
