// See motor_node.h. Topics and parameters (documented in config/hand_motor.yaml):
//   sub  /position_hand | /position_wrist             sign_hand/Prediction
//   sub  /enable_motors_hand | /enable_motors_wrist   std_msgs/Bool
//   pub  ~commands_written                            sign_hand/MotorCommand, one per set frame
//   pub  /diagnostics (diagnostic_updater)            "<node>: board": link state and counters
//   srv  ~enable                                      std_srvs/SetBool, answers the state reached
//   dynamic_reconfigure ~trajectory_rate              cfg/Motor.cfg
//   logger ros.sign_hand.motor                        (rosconsole; ROS_*_NAMED("motor"))
// The topic names are relative (the node's namespace) and remappable.
//   params ~port ~baud_rate ~ack_timeout ~retries ~write_timeout ~reconnect_period
//          ~reconnect_period_max ~heartbeat_period ~enabled_on_start ~status_period
//          ~poses_file  (config/poses.yaml)
//          ~trajectory_rate ~trajectories_file  (config/trajectories.yaml)
//          ~robot_description_file, else robot_description  (urdf/robot_hand.urdf: joint limits)
#include "sign_hand/ros/motor_node.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/callback_queue.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/SetBool.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "sign_hand/MotorCommand.h"
#include "sign_hand/MotorConfig.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/actuate/motor_channel.h"
#include "sign_hand/actuate/pose_file.h"
#include "sign_hand/actuate/robot_joints.h"
#include "sign_hand/actuate/trajectory_file.h"
#include "sign_hand/ros/logger_services.h"
#include "sign_hand/ros/param_reader.h"

namespace sign_hand {
namespace {

// rosconsole's ros.sign_hand.motor: `rosconsole set /hand_motor_node ros.sign_hand.motor debug`.
constexpr const char* kLogger = "motor";

// rosconsole drops messages once ros::shutdown() has run, which roscpp's own SIGINT handler
// does before spin() returns; with our handler the summary is logged while ROS is still up.
std::atomic<bool> g_stop_requested{false};
void requestStop(int) { g_stop_requested = true; }

void rosLog(actuate::LogLevel level, const std::string& message) {
  switch (level) {
    case actuate::LogLevel::kDebug:
      ROS_DEBUG_NAMED(kLogger, "%s", message.c_str());
      break;
    case actuate::LogLevel::kInfo:
      ROS_INFO_NAMED(kLogger, "%s", message.c_str());
      break;
    case actuate::LogLevel::kWarn:
      ROS_WARN_NAMED(kLogger, "%s", message.c_str());
      break;
    case actuate::LogLevel::kError:
      ROS_ERROR_NAMED(kLogger, "%s", message.c_str());
      break;
  }
}

// A table file parameter: "" is the package's config/<name>.
std::string tableFile(const std::string& param, const char* name) {
  return param.empty() ? ros::package::getPath("sign_hand") + "/config/" + name : param;
}

// The pose table and gesture trajectories from their YAML files (~poses_file,
// ~trajectories_file), read as the simulator reads them. Shape and value errors
// (actuate::TableFileError, naming file:line:column and key) stop the node; what needs the pose
// table is checked, and reported, by PoseTable::load and TrajectoryTable::load.
void loadTables(const actuate::MotorNodeConfig& config, actuate::PoseTable& poses,
                actuate::TrajectoryTable& trajectories) {
  const actuate::JointGroup group = config.group;
  const char* group_name = actuate::jointGroupName(group);
  const std::string poses_path = tableFile(config.poses_file, "poses.yaml");
  poses.load(actuate::readPoseFile(poses_path).group(group), rosLog);
  if (poses.size() == 0)
    ROS_WARN_NAMED(kLogger, "no %s poses in %s: only manual targets will move the %s", group_name,
                   poses_path.c_str(), group_name);
  const std::string trajectories_path = tableFile(config.trajectories_file, "trajectories.yaml");
  const actuate::TrajectoryFile file = actuate::readTrajectoryFile(trajectories_path);
  for (const std::string& gesture : file.gestures)
    if (!file.group(group).count(gesture))
      ROS_WARN_NAMED(kLogger, "gesture '%s' in %s has no %s keyframes; its %s will not move for it",
                     gesture.c_str(), trajectories_path.c_str(), group_name, group_name);
  trajectories.load(file.group(group), poses, [&](actuate::LogLevel level, const std::string& m) {
    rosLog(level, trajectories_path + ": " + m);
  });
}

// The robot's joint limits from its URDF (~robot_description_file, else the robot_description
// parameter): each joint's soft limits become the command interval the channel clamps into.
// Without a URDF, or with a bad one (reported), commands are kept in [0,1] only.
void applyJointLimits(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                      actuate::JointGroup group, actuate::MotorChannel& channel) {
  const std::string& file = channel.config().robot_description_file;
  std::string xml;
  try {
    actuate::RobotJoints robot;
    if (!file.empty()) {
      robot = actuate::RobotJoints::load(file);
    } else if (nh.getParam("robot_description", xml)) {
      robot = actuate::RobotJoints::fromXml(xml, nh.resolveName("robot_description"));
    } else {
      ROS_WARN_NAMED(kLogger, "no robot URDF (%s or %s): %s commands are kept in [0,1] only",
                     pnh.resolveName("robot_description_file").c_str(),
                     nh.resolveName("robot_description").c_str(), actuate::jointGroupName(group));
      return;
    }
    std::vector<const actuate::ActuatedJoint*> joints;
    if (group == actuate::JointGroup::kWrist)
      joints.push_back(&robot.wrist());
    else
      for (int f = 0; f < core::kFingerCount; ++f) joints.push_back(&robot.finger(f));
    std::vector<std::pair<double, double>> ranges;
    std::string text;
    for (const auto* j : joints) {
      ranges.push_back(robot.commandRange(*j));
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s %.3f..%.3f rad -> commands %.2f..%.2f",
                    text.empty() ? "" : ", ", j->name.c_str(), j->limit.lower, j->limit.upper,
                    ranges.back().first, ranges.back().second);
      text += buf;
    }
    channel.setCommandRanges(ranges);
    ROS_INFO_NAMED(kLogger, "%s joint limits from %s: %s", actuate::jointGroupName(group),
                   robot.source().c_str(), text.c_str());
  } catch (const actuate::RobotJointsError& e) {
    ROS_ERROR_NAMED(kLogger, "%s; %s commands are kept in [0,1] only", e.what(),
                    actuate::jointGroupName(group));
  }
}

MotorCommand toMsg(const actuate::WrittenFrame& w) {
  MotorCommand msg;
  msg.header.stamp.fromSec(w.write_time);
  msg.source_stamp.fromSec(w.source.stamp);
  msg.source_frame_id = w.source.frame_id;
  msg.label = w.source.label;
  msg.sequence = w.seq;
  msg.acknowledged = w.acknowledged;
  msg.enabled = w.enabled;
  msg.targets.assign(w.targets.begin(), w.targets.end());
  return msg;
}

actuate::PredictionInput fromMsg(const Prediction& msg) {
  actuate::PredictionInput p;
  p.label = msg.label;
  switch (msg.kind) {
    case Prediction::KIND_DYNAMIC:
      p.kind = actuate::PredictionKind::kDynamic;
      break;
    case Prediction::KIND_MANUAL:
      p.kind = actuate::PredictionKind::kManual;
      break;
    default:
      p.kind = actuate::PredictionKind::kStatic;
      break;
  }
  p.rejected = msg.rejected;
  p.targets.assign(msg.targets.begin(), msg.targets.end());
  p.stamp = msg.header.stamp.toSec();
  p.source_frame_id = msg.source_frame_id;
  return p;
}

// Frame-stamp-to-serial-write latency of the set frames written since the last diagnostics
// update (WrittenFrame: write_time and the Prediction's stamp, both ROS time).
struct LatencyWindow {
  std::mutex mutex;
  std::size_t count = 0;
  double sum = 0.0, max = 0.0, last = 0.0;
  void add(double latency) {
    std::lock_guard<std::mutex> lock(mutex);
    ++count;
    sum += latency;
    max = std::max(max, latency);
    last = latency;
  }
};

// The board's health on /diagnostics, from the counters the link and channel keep: ERROR while
// the port is not connected, WARN while the board is silent or when frames were given up since
// the last update, else OK.
void boardStatus(const actuate::MotorChannel& channel, LatencyWindow& latency,
                 std::size_t& failed_before, diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const actuate::MotorLinkStats l = channel.linkStats();
  const actuate::ChannelStats c = channel.stats();
  const char* group = actuate::jointGroupName(channel.config().group);
  const std::string port = channel.config().port;
  const bool connected = channel.linkConnected();
  if (!connected)
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR,
                  "%s board not connected (%s: %zu failed opens; reopening)", group, port.c_str(),
                  l.open_failures);
  else if (l.board_silent)
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN,
                  "%s board silent for %.1f s (no ACK; probing)", group, l.silent_for);
  else if (l.failed > failed_before)
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%s board: %zu frames given up", group,
                  l.failed - failed_before);
  else
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%s board connected, motors %s", group,
                  channel.boardEnabled() ? "enabled" : "disabled");
  failed_before = l.failed;
  stat.add("port", port);
  stat.add("connected", connected);
  stat.add("enabled (requested)", channel.enabled());
  stat.add("enabled (board)", channel.boardEnabled());
  stat.add("transactions", l.transactions);
  stat.add("frames written", l.frames_written);
  stat.add("retransmissions", l.retransmissions);
  stat.add("acks", l.acks);
  stat.add("nacks", l.nacks);
  stat.add("ack timeouts", l.ack_timeouts);
  stat.add("given up", l.failed);
  stat.add("write errors", l.write_errors);
  stat.add("disconnects", l.disconnects);
  stat.add("reconnects", l.reconnects);
  stat.add("open failures", l.open_failures);
  stat.add("board silences", l.board_silences);
  stat.add("superseded", l.superseded);
  stat.add("predictions", c.predictions);
  stat.add("rejected predictions", c.rejected);
  stat.add("unknown labels", c.unknown_label);
  stat.add("refused out of range", c.refused_out_of_range);
  stat.add("trajectories started", c.trajectories.started);
  stat.add("trajectory rate (Hz)", channel.config().trajectory_rate);
  std::lock_guard<std::mutex> lock(latency.mutex);
  stat.add("commands since last update", latency.count);
  if (latency.count > 0) {
    stat.add("latency last (ms)", 1e3 * latency.last);
    stat.add("latency mean (ms)", 1e3 * latency.sum / static_cast<double>(latency.count));
    stat.add("latency max (ms)", 1e3 * latency.max);
  }
  latency.count = 0;
  latency.sum = latency.max = 0.0;
}

// ~enable: switches torque and waits (on its own thread, so commands keep flowing) until the
// board acknowledged the state or one full retry cycle has passed; answers with the state reached.
bool enableService(actuate::MotorChannel& channel, std_srvs::SetBool::Request& req,
                   std_srvs::SetBool::Response& res) {
  channel.setEnabled(req.data);
  const actuate::MotorLinkConfig& link = channel.config().link;
  const double budget =
      (link.retries + 1) * (link.ack_timeout + link.write_timeout) + 2 * link.ack_timeout;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(budget);
  while (channel.boardEnabled() != req.data && ros::WallTime::now() < deadline && ros::ok())
    ros::WallDuration(0.005).sleep();
  const char* group = actuate::jointGroupName(channel.config().group);
  const bool reached = channel.boardEnabled() == req.data;
  res.success = reached;
  char buf[256];
  if (reached)
    std::snprintf(buf, sizeof buf, "%s motors %s (acknowledged by the board)", group,
                  req.data ? "enabled" : "disabled");
  else
    std::snprintf(buf, sizeof buf,
                  "%s motors: %s requested, the board is still %s after %.2f s (port %s); sent "
                  "again when it answers",
                  group, req.data ? "enable" : "disable",
                  channel.boardEnabled() ? "enabled" : "disabled", budget,
                  channel.linkConnected() ? "connected" : "NOT connected");
  res.message = buf;
  ROS_INFO_NAMED(kLogger, "~enable %s: %s", req.data ? "true" : "false", buf);
  return true;
}

}  // namespace

int runMotorNode(int argc, char** argv, const char* node_name, actuate::JointGroup group) {
  ros::init(argc, argv, node_name, ros::init_options::NoSigintHandler);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  guardLoggerServices();  // Debian 12: ~get_loggers crashes the node (logger_services.h)

  actuate::MotorNodeConfig config = actuate::MotorNodeConfig::defaults(group);
  core::ParamTable table = config.params();
  for (const std::string& w : readParams(pnh, table, node_name).wrong_type)
    ROS_WARN_NAMED(kLogger, "%s; using the default", w.c_str());
  // A motor node keeps running on a bad value: it warns and uses the default.
  for (const std::string& warning : config.sanitize())
    ROS_WARN_NAMED(kLogger, "%s", warning.c_str());

  actuate::PoseTable poses(group);
  actuate::TrajectoryTable trajectories(group);
  try {
    loadTables(config, poses, trajectories);
  } catch (const actuate::TableFileError& e) {
    ROS_FATAL_NAMED(kLogger, "%s: %s", node_name, e.what());
    return 1;
  }
  ROS_INFO_NAMED(
      kLogger,
      "%s: %zu poses, %zu gesture trajectories at %g Hz, port %s at %d baud, motors %s on "
      "start",
      node_name, poses.size(), trajectories.size(), config.trajectory_rate, config.port.c_str(),
      config.baud_rate, config.link.enabled_on_start ? "enabled" : "disabled");

  ros::Publisher written_pub = pnh.advertise<MotorCommand>("commands_written", 50);
  LatencyWindow latency;
  actuate::MotorChannel channel(
      config, std::move(poses), nullptr,
      [&written_pub, &latency](const actuate::WrittenFrame& w) {
        if (w.source.stamp > 0.0) latency.add(w.write_time - w.source.stamp);
        written_pub.publish(toMsg(w));
      },
      rosLog, [] { return ros::Time::now().toSec(); });
  // Gestures are paced by the wall clock: a replayed bag's clock may pause or jump, the servos'
  // motion does not.
  channel.setTrajectories(std::move(trajectories), [] { return ros::WallTime::now().toSec(); });
  applyJointLimits(nh, pnh, group, channel);

  ros::Subscriber prediction_sub = nh.subscribe<Prediction>(
      actuate::predictionTopic(group), 20,
      [&channel](const Prediction::ConstPtr& msg) { channel.handlePrediction(fromMsg(*msg)); });
  ros::Subscriber enable_sub = nh.subscribe<std_msgs::Bool>(
      actuate::enableTopic(group), 5,
      [&channel](const std_msgs::Bool::ConstPtr& msg) { channel.setEnabled(msg->data); });
  // Wall time: the status should keep coming while a replayed bag is paused.
  ros::WallTimer status_timer;
  if (config.status_period > 0.0)
    status_timer = pnh.createWallTimer(
        ros::WallDuration(config.status_period), [&channel](const ros::WallTimerEvent&) {
          ROS_INFO_NAMED(kLogger, "%s", channel.statusLine().c_str());
        });

  // Playback: one short, non-blocking tick per sample period, on the same spinner thread as the
  // callbacks (the channel's mutex orders samples against new commands either way).
  ros::WallTimer trajectory_timer =
      pnh.createWallTimer(ros::WallDuration(1.0 / config.trajectory_rate),
                          [&channel](const ros::WallTimerEvent&) { channel.tick(); });

  // Live tuning: the server starts from ~trajectory_rate and applies each change at once (the
  // next gesture is sampled at the new rate; one playing keeps its own).
  dynamic_reconfigure::Server<MotorConfig> reconfigure(pnh);
  reconfigure.setCallback([&](MotorConfig& c, std::uint32_t) {
    if (c.trajectory_rate == channel.config().trajectory_rate) return;
    if (!channel.setTrajectoryRate(c.trajectory_rate)) return;
    trajectory_timer.setPeriod(ros::WallDuration(1.0 / c.trajectory_rate));
    ROS_INFO_NAMED(kLogger, "%s: trajectory_rate now %g Hz", node_name, c.trajectory_rate);
  });

  // /diagnostics: "<node>: board" (diagnostic_updater reads ~diagnostic_period, default 1 s).
  diagnostic_updater::Updater updater(nh, pnh);
  updater.setHardwareID(config.port);
  std::size_t failed_before = 0;
  updater.add("board", [&](diagnostic_updater::DiagnosticStatusWrapper& stat) {
    boardStatus(channel, latency, failed_before, stat);
  });
  ros::WallTimer diagnostics_timer = pnh.createWallTimer(
      ros::WallDuration(0.1), [&updater](const ros::WallTimerEvent&) { updater.update(); });

  // ~enable on its own queue and thread: it waits for the board's answer.
  ros::CallbackQueue service_queue;
  ros::NodeHandle service_nh("~");
  service_nh.setCallbackQueue(&service_queue);
  ros::ServiceServer enable_service =
      service_nh.advertiseService<std_srvs::SetBool::Request, std_srvs::SetBool::Response>(
          "enable", [&channel](std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
            return enableService(channel, req, res);
          });
  ros::AsyncSpinner service_spinner(1, &service_queue);
  service_spinner.start();

  channel.start();
  ros::AsyncSpinner spinner(1);  // one thread: callbacks stay in order (they never block)
  spinner.start();
  while (ros::ok() && !g_stop_requested) ros::WallDuration(0.05).sleep();
  spinner.stop();
  service_spinner.stop();
  channel.stop();
  if (ros::ok())
    ROS_INFO_NAMED(kLogger, "%s", channel.summary().c_str());
  else  // shut down from outside (rosnode kill): rosconsole is gone
    std::printf("%s\n", channel.summary().c_str());
  ros::shutdown();
  return 0;
}

}  // namespace sign_hand
