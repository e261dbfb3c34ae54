#include "sign_hand/actuate/motor_channel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sign_hand/actuate/termios_serial_port.h"

namespace sign_hand::actuate {
namespace {

std::unique_ptr<SerialPort> defaultPort(const MotorNodeConfig& config,
                                        std::unique_ptr<SerialPort> port) {
  if (port) return port;
  return std::make_unique<TermiosSerialPort>(config.port, config.baud_rate);
}

std::string formatTargets(const std::vector<double>& targets) {
  std::string out = "[";
  char buf[16];
  for (std::size_t i = 0; i < targets.size(); ++i) {
    std::snprintf(buf, sizeof(buf), i ? ", %.2f" : "%.2f", targets[i]);
    out += buf;
  }
  return out + "]";
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string formatPlayer(const PlayerStats& p) {
  return "trajectories " + std::to_string(p.started) + " (completed " +
         std::to_string(p.completed) + ", interrupted " + std::to_string(p.interrupted) +
         ", samples " + std::to_string(p.samples) + ", skipped " + std::to_string(p.skipped) + ")";
}

}  // namespace

MotorNodeConfig MotorNodeConfig::defaults(JointGroup group) {
  MotorNodeConfig c;
  c.group = group;
  c.link.group = group;
  c.port = group == JointGroup::kHand ? "/dev/ttyACM0" : "/dev/ttyACM1";
  return c;
}

core::ParamTable MotorNodeConfig::params() {
  using namespace core;  // the table and its checks
  ParamTable t;
  t.add("port", &port, "serial device of the board (a symlink is fine)", notEmpty())
      .add("baud_rate", &baud_rate, "line rate, 8N1 (a CDC-ACM board ignores it)")
      .add("ack_timeout", &link.ack_timeout, "s to wait for an ACK before retransmitting",
           positive())
      .add("retries", &link.retries, "retransmissions before a frame is given up", nonNegative())
      .add("write_timeout", &link.write_timeout, "s for one frame to leave the port", positive())
      .add("reconnect_period", &link.reconnect_period, "s before reopening a vanished port",
           positive())
      .add("reconnect_period_max", &link.reconnect_period_max,
           "s, the longest reopen period (it doubles after each failure)")
      .add("heartbeat_period", &link.heartbeat_period, "s of idle link before a ping; 0: none")
      .add("enabled_on_start", &link.enabled_on_start, "torque state at start and reconnect")
      .add("status_period", &status_period, "s between status lines; <= 0: none")
      .add("diagnostic_period", &diagnostic_period, "s between /diagnostics updates", positive())
      .add("trajectory_rate", &trajectory_rate, "Hz, samples of a gesture trajectory", positive())
      .add("robot_description_file", &robot_description_file,
           "the robot's URDF (joint limits); \"\": the robot_description parameter")
      .add("poses_file", &poses_file,
           "the pose table (YAML); \"\": the package's config/poses.yaml")
      .add("trajectories_file", &trajectories_file,
           "the gesture trajectories (YAML); \"\": the package's config/trajectories.yaml");
  return t;
}

std::vector<std::string> MotorNodeConfig::sanitize() {
  std::vector<std::string> warnings;
  if (link.retries < 0) {  // fewer retries than none is none, not the default three
    warnings.push_back("~retries must be >= 0; using 0");
    link.retries = 0;
  }
  // The table's defaults are this group's (params() on a copy made from defaults(group)).
  MotorNodeConfig d = defaults(group);
  core::ParamTable defaults_table = d.params();
  core::ParamTable table = params();
  for (core::ParamSpec& s : table) s.default_value = defaults_table.find(s.name)->value();
  for (std::string& w : table.restoreInvalid()) warnings.push_back(std::move(w));
  if (!(link.reconnect_period_max >= link.reconnect_period)) {
    warnings.push_back("~reconnect_period_max is below ~reconnect_period; using the latter");
    link.reconnect_period_max = link.reconnect_period;
  }
  link.group = group;
  return warnings;
}

std::string predictionTopic(JointGroup group) {
  // Relative: resolved in the node's namespace (ROS_NAMESPACE, <group ns>), remappable.
  return std::string("position_") + jointGroupName(group);
}

std::string enableTopic(JointGroup group) {
  return std::string("enable_motors_") + jointGroupName(group);
}

MotorChannel::MotorChannel(MotorNodeConfig config, PoseTable poses,
                           std::unique_ptr<SerialPort> port, MotorLink::WrittenCallback on_written,
                           LogFn log, MotorLink::NowFn now)
    : config_(std::move(config)),
      poses_(std::move(poses)),
      log_(log),
      trajectories_(config_.group),
      clock_(steadySeconds),
      link_(defaultPort(config_, std::move(port)), config_.link, std::move(on_written), log,
            std::move(now)),
      player_(config_.trajectory_rate, [this](TargetCommand c) { submitLocked(std::move(c)); }) {}

bool MotorChannel::setCommandRanges(std::vector<std::pair<double, double>> ranges) {
  if (!ranges.empty() && ranges.size() != static_cast<std::size_t>(jointCount(config_.group)))
    return false;
  for (const auto& [lo, hi] : ranges)
    if (!(lo >= 0.0 && lo <= hi && hi <= 1.0)) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  ranges_ = std::move(ranges);
  return true;
}

void MotorChannel::submitLocked(TargetCommand command) {
  // The last door before the link: whatever the source (pose, manual, trajectory sample),
  // nothing non-finite or outside [0,1] becomes a motor command.
  for (double t : command.targets)
    if (!(t >= 0.0 && t <= 1.0)) {
      ++stats_.refused_out_of_range;
      return;
    }
  bool limited = false;
  for (std::size_t j = 0; j < ranges_.size() && j < command.targets.size(); ++j) {
    const double t = std::clamp(command.targets[j], ranges_[j].first, ranges_[j].second);
    limited = limited || t != command.targets[j];
    command.targets[j] = t;
  }
  if (limited) ++stats_.joint_limited;
  link_.submit(std::move(command));  // never blocks: a mailbox
}

void MotorChannel::setTrajectories(TrajectoryTable trajectories, MotorLink::NowFn clock) {
  std::lock_guard<std::mutex> lock(mutex_);
  player_.interrupt();  // it may hold a copy of a gesture the new table changes
  trajectories_ = std::move(trajectories);
  clock_ = clock ? std::move(clock) : MotorLink::NowFn(steadySeconds);
}

MotorChannel::Resolution MotorChannel::resolveLocked(const PredictionInput& p,
                                                     std::optional<Problem>& problem) {
  ++stats_.predictions;
  if (p.rejected) {
    ++stats_.rejected;
    return {};
  }
  if (p.kind == PredictionKind::kDynamic && p.targets.empty()) {
    if (const Trajectory* t = trajectories_.find(p.label)) return {std::nullopt, t};
    // A gesture without a trajectory still shows its handshape when the pose table has one.
    if (!poses_.lookup(p.label)) {
      ++stats_.unknown_gesture;
      problem = Problem{LogLevel::kWarn, "gesture:" + p.label,
                        "no " + std::string(jointGroupName(config_.group)) +
                            " trajectory (config/trajectories.yaml) or pose for gesture '" +
                            p.label + "'; nothing sent"};
      return {};
    }
    ++stats_.gesture_as_pose;
  }
  return {commandLocked(p, problem), nullptr};
}

std::optional<TargetCommand> MotorChannel::commandLocked(const PredictionInput& p,
                                                         std::optional<Problem>& problem) {
  TargetCommand command;
  command.source = CommandSource{p.label, p.stamp, p.source_frame_id};
  if (p.targets.empty()) {
    std::optional<std::vector<double>> pose = poses_.lookup(p.label);
    if (!pose) {
      ++stats_.unknown_label;
      problem = Problem{LogLevel::kWarn, "unknown:" + p.label,
                        "no " + std::string(jointGroupName(config_.group)) + " pose for label '" +
                            p.label + "' (config/poses.yaml); nothing sent"};
      return std::nullopt;
    }
    ++stats_.from_pose;
    command.targets = std::move(*pose);
    return command;
  }
  const std::size_t expected = static_cast<std::size_t>(jointCount(config_.group));
  if (p.targets.size() != expected) {
    ++stats_.bad_target_count;
    problem = Problem{LogLevel::kError, "count",
                      "manual command with " + std::to_string(p.targets.size()) +
                          " targets ignored: the " + jointGroupName(config_.group) + " needs " +
                          std::to_string(expected)};
    return std::nullopt;
  }
  if (!allFinite(p.targets)) {
    // Clamping would turn NaN into an end stop: a manual target must be a number.
    ++stats_.non_finite;
    problem = Problem{LogLevel::kError, "non_finite",
                      "manual command with non-finite targets " + formatTargets(p.targets) +
                          " ignored (prediction '" + p.label + "', frame " +
                          std::to_string(p.source_frame_id) + ")"};
    return std::nullopt;
  }
  ++stats_.manual;
  command.targets = p.targets;
  if (clampTargets(command.targets)) {
    ++stats_.clamped;
    problem = Problem{LogLevel::kWarn, "clamp",
                      "manual targets " + formatTargets(p.targets) + " clamped to " +
                          formatTargets(command.targets)};
  }
  return command;
}

void MotorChannel::handlePrediction(const PredictionInput& prediction) {
  std::optional<Problem> problem;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Resolution r = resolveLocked(prediction, problem);
    // Predictions that send nothing (rejected, unknown, malformed) leave a gesture playing.
    if (r.trajectory) {
      player_.start(*r.trajectory,
                    CommandSource{prediction.label, prediction.stamp, prediction.source_frame_id},
                    clock_());
    } else if (r.command) {
      player_.interrupt();
      submitLocked(std::move(*r.command));
    }
  }
  // Logging outside the lock: the log sink may be slow.
  if (problem) throttle_.log(log_, problem->level, problem->key, problem->message);
}

void MotorChannel::setEnabled(bool enabled) {
  if (link_.enabled() != enabled && log_)
    log_(LogLevel::kInfo, std::string(enabled ? "enabling" : "disabling") + " the " +
                              jointGroupName(config_.group) + " motors");
  if (!enabled) {
    // The gesture stops where it is; enabling again sends that last sample, not the rest.
    std::lock_guard<std::mutex> lock(mutex_);
    player_.interrupt();
  }
  link_.setEnabled(enabled);
}

bool MotorChannel::setTrajectoryRate(double rate) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!player_.setRate(rate)) return false;
  config_.trajectory_rate = rate;
  return true;
}

bool MotorChannel::tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  return player_.tick(clock_());
}

ChannelStats MotorChannel::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ChannelStats s = stats_;
  s.trajectories = player_.stats();
  return s;
}

std::string MotorChannel::statusLine() const {
  const ChannelStats c = stats();
  return std::string(jointGroupName(config_.group)) + ": " +
         (link_.connected() ? "connected" : "NOT connected") + " to " + link_.portName() +
         (link_.enabled() ? ", enabled" : ", disabled") + "; predictions " +
         std::to_string(c.predictions) + " (rejected " + std::to_string(c.rejected) +
         ", unknown label " + std::to_string(c.unknown_label) + ", unknown gesture " +
         std::to_string(c.unknown_gesture) + ", manual " + std::to_string(c.manual) +
         ", bad target count " + std::to_string(c.bad_target_count) + ", non-finite " +
         std::to_string(c.non_finite) + ", refused out of range " +
         std::to_string(c.refused_out_of_range) + "); " + formatPlayer(c.trajectories) +
         "; link: " + formatStats(link_.stats());
}

std::string MotorChannel::summary() const {
  const ChannelStats c = stats();
  const MotorLinkStats l = link_.stats();
  return std::string(jointGroupName(config_.group)) + " motor summary (" + link_.portName() +
         "):\n  predictions " + std::to_string(c.predictions) + ": from pose " +
         std::to_string(c.from_pose) + ", manual " + std::to_string(c.manual) + " (clamped " +
         std::to_string(c.clamped) + "), rejected " + std::to_string(c.rejected) +
         ", narrowed into the joint limits " + std::to_string(c.joint_limited) +
         ", unknown label " + std::to_string(c.unknown_label) + ", bad target count " +
         std::to_string(c.bad_target_count) + ", non-finite " + std::to_string(c.non_finite) +
         ", refused out of range " + std::to_string(c.refused_out_of_range) +
         "\n  gestures: " + formatPlayer(c.trajectories) + ", as a pose " +
         std::to_string(c.gesture_as_pose) + ", unknown " + std::to_string(c.unknown_gesture) +
         " (samples the link replaced before sending count as superseded below)\n  link: " +
         formatStats(l);
}

}  // namespace sign_hand::actuate
