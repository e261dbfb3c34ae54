// Everything hand_motor_node and wrist_motor_node do, minus ROS: turning predictions into
// targets (pose table or manual targets), the enable switch, counters, status text, and the
// MotorLink that owns the serial port. The two nodes differ only in their JointGroup, so both
// mains are thin wiring over this class.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sign_hand/actuate/link_log.h"
#include "sign_hand/actuate/motor_link.h"
#include "sign_hand/actuate/pose_table.h"
#include "sign_hand/actuate/serial_port.h"

namespace sign_hand::core {

struct MotorNodeConfig {
  JointGroup group = JointGroup::kHand;
  std::string port;  // device path (a symlink is fine)
  int baud_rate = 115200;
  double status_period = 10.0;  // s between status lines; <= 0: none
  MotorLinkConfig link;

  // The defaults of a node driving `group` (hand: /dev/ttyACM0, wrist: /dev/ttyACM1).
  static MotorNodeConfig defaults(JointGroup group);

  // Private parameter name -> field, so the node reads every parameter with one loop and the
  // names live in one place (they are documented in config/hand_motor.yaml).
  struct Param {
    const char* name;
    std::variant<std::string*, int*, double*, bool*> value;
  };
  std::vector<Param> params();

  // Replaces unusable values with the defaults; returns a warning for each.
  std::vector<std::string> sanitize();
};

// The ROS-free view of a sign_hand/Prediction.
struct PredictionInput {
  std::string label;
  bool rejected = false;
  std::vector<double> targets;  // manual targets; empty: use the label's pose
  double stamp = 0.0;           // s
  std::int64_t source_frame_id = -1;
};

struct ChannelStats {
  std::size_t predictions = 0;
  std::size_t rejected = 0;          // skipped: below the classifier's threshold
  std::size_t from_pose = 0;         // sent from the pose table
  std::size_t manual = 0;            // sent from explicit targets
  std::size_t unknown_label = 0;     // no pose for the label: nothing sent
  std::size_t bad_target_count = 0;  // manual targets of the wrong length: nothing sent
  std::size_t clamped = 0;           // manual targets clamped into [0,1]
};

// Topics, shared with the classifier and documented in msg/Prediction.msg.
std::string predictionTopic(JointGroup group);  // "/position_hand" / "/position_wrist"
std::string enableTopic(JointGroup group);      // "/enable_motors_hand" / "/enable_motors_wrist"

class MotorChannel {
 public:
  // `port` may be null: a TermiosSerialPort on config.port at config.baud_rate is used.
  MotorChannel(MotorNodeConfig config, PoseTable poses, std::unique_ptr<SerialPort> port,
               MotorLink::WrittenCallback on_written, LogFn log, MotorLink::NowFn now = {});

  void start() { link_.start(); }
  void stop() { link_.stop(); }

  // Never blocks; call from the subscriber callbacks.
  void handlePrediction(const PredictionInput& prediction);
  void setEnabled(bool enabled);

  ChannelStats stats() const;
  MotorLinkStats linkStats() const { return link_.stats(); }
  const MotorNodeConfig& config() const { return config_; }
  const PoseTable& poses() const { return poses_; }

  std::string statusLine() const;  // one line of counters, for the periodic status
  std::string summary() const;     // the shutdown summary (several lines)

 private:
  struct Problem {
    LogLevel level;
    std::string key;  // throttle key
    std::string message;
  };
  // Counts the prediction and turns it into a command, or explains why not. mutex_ held.
  std::optional<TargetCommand> resolveLocked(const PredictionInput& prediction,
                                             std::optional<Problem>& problem);

  MotorNodeConfig config_;
  PoseTable poses_;
  LogFn log_;
  LogThrottle throttle_;
  mutable std::mutex mutex_;  // guards stats_ and poses_ (callbacks may run on several threads)
  ChannelStats stats_;
  MotorLink link_;
};

}  // namespace sign_hand::core
