// Everything hand_motor_node and wrist_motor_node do, minus ROS: turning predictions into
// targets (pose table, gesture trajectories or manual targets), the enable switch, counters,
// status text, and the MotorLink that owns the serial port. The two nodes differ only in their
// JointGroup, so both mains are thin wiring over this class.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/actuate/link_log.h"
#include "sign_hand/actuate/motor_link.h"
#include "sign_hand/actuate/pose_table.h"
#include "sign_hand/actuate/serial_port.h"
#include "sign_hand/actuate/trajectory_player.h"
#include "sign_hand/actuate/trajectory_table.h"
#include "sign_hand/util/param_table.h"

namespace sign_hand::actuate {

struct MotorNodeConfig {
  JointGroup group = JointGroup::kHand;
  std::string port;  // device path (a symlink is fine)
  int baud_rate = 115200;
  double status_period = 10.0;     // s between status lines; <= 0: none
  double diagnostic_period = 1.0;  // s between /diagnostics updates (diagnostic_updater reads it)
  double trajectory_rate = 50.0;   // Hz, samples of a gesture trajectory sent to the link
  // The robot's URDF (joint limits, setCommandRanges()); "": the robot_description parameter.
  std::string robot_description_file;
  // The pose table and gesture trajectories (pose_file.h, trajectory_file.h); "": the
  // package's config/poses.yaml and config/trajectories.yaml.
  std::string poses_file;
  std::string trajectories_file;
  MotorLinkConfig link;

  // The defaults of a node driving `group` (hand: /dev/ttyACM0, wrist: /dev/ttyACM1).
  static MotorNodeConfig defaults(JointGroup group);

  // The node's private parameters (documented in config/hand_motor.yaml): name, field,
  // default (this config's value when called on defaults()), check, doc. The node reads them
  // with one loop; the table points into this config.
  core::ParamTable params();

  // Replaces unusable values with the defaults (negative ~retries with 0, a
  // ~reconnect_period_max below ~reconnect_period with the latter); a warning for each.
  std::vector<std::string> sanitize();
};

// sign_hand/Prediction's kind (KIND_STATIC, KIND_DYNAMIC, KIND_MANUAL).
enum class PredictionKind { kStatic, kDynamic, kManual };

// The ROS-free view of a sign_hand/Prediction.
struct PredictionInput {
  std::string label;
  PredictionKind kind = PredictionKind::kStatic;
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
  std::size_t non_finite = 0;        // manual targets with NaN or inf: nothing sent
  std::size_t refused_out_of_range =
      0;                            // commands with a target outside [0,1] at the link: dropped
  std::size_t gesture_as_pose = 0;  // dynamic labels without a trajectory, sent as a pose
  std::size_t unknown_gesture = 0;  // dynamic labels with neither trajectory nor pose
  std::size_t joint_limited = 0;    // commands narrowed into the robot's joint limits
  PlayerStats trajectories;         // gesture playback (started, interrupted, samples, ...)
};

// Topics, shared with the classifier and documented in msg/Prediction.msg.
// Relative names, resolved in the node's namespace and remappable.
std::string predictionTopic(JointGroup group);  // "position_hand" / "position_wrist"
std::string enableTopic(JointGroup group);      // "enable_motors_hand" / "enable_motors_wrist"

class MotorChannel {
 public:
  // `port` may be null: a TermiosSerialPort on config.port at config.baud_rate is used.
  MotorChannel(MotorNodeConfig config, PoseTable poses, std::unique_ptr<SerialPort> port,
               MotorLink::WrittenCallback on_written, LogFn log, MotorLink::NowFn now = {});

  // Installs the gesture trajectories (config/trajectories.yaml) and the clock that paces
  // them (s, monotonic; defaults to std::chrono::steady_clock). Call before start().
  void setTrajectories(TrajectoryTable trajectories, MotorLink::NowFn clock = {});
  // The robot's joint limits as command intervals, one [lo, hi] per joint (within [0,1]; the
  // URDF's soft limits, sim::RobotHand::commandRange): every command and trajectory sample is
  // clamped into them before it reaches the link. Empty (the default): [0,1] only. Returns
  // false (and changes nothing) for the wrong number of joints or an interval outside [0,1].
  bool setCommandRanges(std::vector<std::pair<double, double>> ranges);

  void start() { link_.start(); }
  void stop() { link_.stop(); }

  // Never blocks; call from the subscriber callbacks. A KIND_DYNAMIC label with a trajectory
  // starts playing it; any other prediction that yields a command (and disabling the motors)
  // interrupts a running trajectory, and its command is the next one the link gets.
  void handlePrediction(const PredictionInput& prediction);
  void setEnabled(bool enabled);

  // Submits the trajectory sample now due, if any; call at config().trajectory_rate (a timer).
  // Returns whether a trajectory is playing. Never blocks.
  bool tick();

  // Live tuning (dynamic_reconfigure): the sample rate of the next gesture started (Hz, > 0;
  // false and unchanged otherwise). The caller re-times the timer that calls tick().
  bool setTrajectoryRate(double rate);
  // The torque state the board last acknowledged (false before the first answer), as against
  // the requested one (MotorLink::enabled()).
  bool boardEnabled() const { return link_.boardEnabled(); }
  bool enabled() const { return link_.enabled(); }  // the requested torque state
  bool linkConnected() const { return link_.connected(); }

  ChannelStats stats() const;
  MotorLinkStats linkStats() const { return link_.stats(); }
  const MotorNodeConfig& config() const { return config_; }
  const PoseTable& poses() const { return poses_; }
  const TrajectoryTable& trajectories() const { return trajectories_; }

  std::string statusLine() const;  // one line of counters, for the periodic status
  std::string summary() const;     // the shutdown summary (several lines)

 private:
  struct Problem {
    LogLevel level;
    std::string key;  // throttle key
    std::string message;
  };
  // What a prediction asks for: a command, a trajectory to play, or neither.
  struct Resolution {
    std::optional<TargetCommand> command;
    const Trajectory* trajectory = nullptr;
  };
  // Counts the prediction and resolves it, or explains why nothing. mutex_ held.
  Resolution resolveLocked(const PredictionInput& prediction, std::optional<Problem>& problem);
  std::optional<TargetCommand> commandLocked(const PredictionInput& prediction,
                                             std::optional<Problem>& problem);
  // Clamps into ranges_ and submits. mutex_ held (the player's submit runs under it too).
  void submitLocked(TargetCommand command);

  MotorNodeConfig config_;
  PoseTable poses_;
  LogFn log_;
  LogThrottle throttle_;
  // Guards stats_, poses_, trajectories_ and player_ (callbacks may run on several threads),
  // and is held across every link_.submit(): a trajectory sample and the command interrupting
  // it are submitted in one order, so no sample of the old gesture can follow the new command.
  mutable std::mutex mutex_;
  ChannelStats stats_;
  std::vector<std::pair<double, double>> ranges_;
  TrajectoryTable trajectories_;
  MotorLink::NowFn clock_;  // paces trajectories
  MotorLink link_;
  TrajectoryPlayer player_;  // submits into link_
};

}  // namespace sign_hand::actuate
