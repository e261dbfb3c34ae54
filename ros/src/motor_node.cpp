// See motor_node.h. Topics and parameters (documented in config/hand_motor.yaml):
//   sub  /position_hand | /position_wrist             sign_hand/Prediction
//   sub  /enable_motors_hand | /enable_motors_wrist   std_msgs/Bool
//   pub  ~commands_written                            sign_hand/MotorCommand, one per set frame
//   params ~port ~baud_rate ~ack_timeout ~retries ~write_timeout ~reconnect_period
//          ~reconnect_period_max ~heartbeat_period ~enabled_on_start ~status_period
//          ~poses/<hand|wrist>/<label>  (config/poses.yaml)
#include "sign_hand/ros/motor_node.h"

#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/actuate/motor_channel.h"

namespace sign_hand {
namespace {

// rosconsole drops messages once ros::shutdown() has run, which roscpp's own SIGINT handler
// does before spin() returns; with our handler the summary is logged while ROS is still up.
std::atomic<bool> g_stop_requested{false};
void requestStop(int) { g_stop_requested = true; }

void rosLog(core::LogLevel level, const std::string& message) {
  switch (level) {
    case core::LogLevel::kDebug: ROS_DEBUG("%s", message.c_str()); break;
    case core::LogLevel::kInfo: ROS_INFO("%s", message.c_str()); break;
    case core::LogLevel::kWarn: ROS_WARN("%s", message.c_str()); break;
    case core::LogLevel::kError: ROS_ERROR("%s", message.c_str()); break;
  }
}

bool toDouble(const XmlRpc::XmlRpcValue& v, double& out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    out = static_cast<double>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    out = static_cast<int>(v);
  else
    return false;
  return true;
}

// ~poses/<group>: a struct of label -> number (wrist) or list of numbers (hand). Shape errors
// are reported here; value checks (count, range) are the PoseTable's.
std::map<std::string, std::vector<double>> readPoses(const ros::NodeHandle& pnh,
                                                     core::JointGroup group) {
  std::map<std::string, std::vector<double>> poses;
  const std::string key = std::string("poses/") + core::jointGroupName(group);
  XmlRpc::XmlRpcValue tree;
  if (!pnh.getParam(key, tree) || tree.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    ROS_WARN(
        "no pose table at %s (load config/poses.yaml): only manual targets will move "
        "the %s",
        pnh.resolveName(key).c_str(), core::jointGroupName(group));
    return poses;
  }
  for (auto& [label, value] : tree) {
    std::vector<double> targets;
    double d = 0.0;
    bool ok = true;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeArray) {
      for (int i = 0; ok && i < value.size(); ++i) {
        ok = toDouble(value[i], d);
        targets.push_back(d);
      }
    } else {
      ok = toDouble(value, d);
      targets.push_back(d);
    }
    if (ok)
      poses[label] = targets;
    else
      ROS_ERROR("pose '%s' in %s is not a number or list of numbers; ignored", label.c_str(),
                pnh.resolveName(key).c_str());
  }
  return poses;
}

MotorCommand toMsg(const core::WrittenFrame& w) {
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

core::PredictionInput fromMsg(const Prediction& msg) {
  core::PredictionInput p;
  p.label = msg.label;
  p.rejected = msg.rejected;
  p.targets.assign(msg.targets.begin(), msg.targets.end());
  p.stamp = msg.header.stamp.toSec();
  p.source_frame_id = msg.source_frame_id;
  return p;
}

}  // namespace

int runMotorNode(int argc, char** argv, const char* node_name, core::JointGroup group) {
  ros::init(argc, argv, node_name, ros::init_options::NoSigintHandler);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  core::MotorNodeConfig config = core::MotorNodeConfig::defaults(group);
  for (const auto& p : config.params())
    std::visit([&](auto* value) { pnh.param(p.name, *value, *value); }, p.value);
  for (const std::string& warning : config.sanitize()) ROS_WARN("%s", warning.c_str());

  core::PoseTable poses(group);
  poses.load(readPoses(pnh, group), rosLog);
  ROS_INFO("%s: %zu poses, port %s at %d baud, motors %s on start", node_name, poses.size(),
           config.port.c_str(), config.baud_rate,
           config.link.enabled_on_start ? "enabled" : "disabled");

  ros::Publisher written_pub = pnh.advertise<MotorCommand>("commands_written", 50);
  core::MotorChannel channel(
      config, std::move(poses), nullptr,
      [&written_pub](const core::WrittenFrame& w) { written_pub.publish(toMsg(w)); }, rosLog,
      [] { return ros::Time::now().toSec(); });

  ros::Subscriber prediction_sub = nh.subscribe<Prediction>(
      core::predictionTopic(group), 20,
      [&channel](const Prediction::ConstPtr& msg) { channel.handlePrediction(fromMsg(*msg)); });
  ros::Subscriber enable_sub = nh.subscribe<std_msgs::Bool>(
      core::enableTopic(group), 5,
      [&channel](const std_msgs::Bool::ConstPtr& msg) { channel.setEnabled(msg->data); });
  // Wall time: the status should keep coming while a replayed bag is paused.
  ros::WallTimer status_timer;
  if (config.status_period > 0.0)
    status_timer = pnh.createWallTimer(
        ros::WallDuration(config.status_period),
        [&channel](const ros::WallTimerEvent&) { ROS_INFO("%s", channel.statusLine().c_str()); });

  channel.start();
  ros::AsyncSpinner spinner(1);  // one thread: callbacks stay in order (they never block)
  spinner.start();
  while (ros::ok() && !g_stop_requested) ros::WallDuration(0.05).sleep();
  spinner.stop();
  channel.stop();
  if (ros::ok())
    ROS_INFO("%s", channel.summary().c_str());
  else  // shut down from outside (rosnode kill): rosconsole is gone
    std::printf("%s\n", channel.summary().c_str());
  ros::shutdown();
  return 0;
}

}  // namespace sign_hand
