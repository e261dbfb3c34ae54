// See motor_node.h. Topics and parameters (documented in config/hand_motor.yaml):
//   sub  /position_hand | /position_wrist             sign_hand/Prediction
//   sub  /enable_motors_hand | /enable_motors_wrist   std_msgs/Bool
//   pub  ~commands_written                            sign_hand/MotorCommand, one per set frame
//   params ~port ~baud_rate ~ack_timeout ~retries ~write_timeout ~reconnect_period
//          ~reconnect_period_max ~heartbeat_period ~enabled_on_start ~status_period
//          ~poses/<hand|wrist>/<label>  (config/poses.yaml)
//          ~trajectory_rate ~trajectories/<gesture>/<hand|wrist>  (config/trajectories.yaml)
//          ~robot_description_file, else robot_description  (urdf/robot_hand.urdf: joint limits)
#include "sign_hand/ros/motor_node.h"

#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/actuate/motor_channel.h"
#include "sign_hand/actuate/robot_joints.h"
#include "sign_hand/ros/param_reader.h"

namespace sign_hand {
namespace {

// rosconsole drops messages once ros::shutdown() has run, which roscpp's own SIGINT handler
// does before spin() returns; with our handler the summary is logged while ROS is still up.
std::atomic<bool> g_stop_requested{false};
void requestStop(int) { g_stop_requested = true; }

void rosLog(actuate::LogLevel level, const std::string& message) {
  switch (level) {
    case actuate::LogLevel::kDebug: ROS_DEBUG("%s", message.c_str()); break;
    case actuate::LogLevel::kInfo: ROS_INFO("%s", message.c_str()); break;
    case actuate::LogLevel::kWarn: ROS_WARN("%s", message.c_str()); break;
    case actuate::LogLevel::kError: ROS_ERROR("%s", message.c_str()); break;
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

// A number or a list of numbers (a wrist target may be written either way).
bool toTargets(const XmlRpc::XmlRpcValue& value, std::vector<double>& targets) {
  targets.clear();
  double d = 0.0;
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    if (!toDouble(value, d)) return false;
    targets.push_back(d);
    return true;
  }
  for (int i = 0; i < value.size(); ++i) {
    if (!toDouble(value[i], d)) return false;
    targets.push_back(d);
  }
  return true;
}

// One keyframe: a struct {time: s, pose: "label"} or {time: s, targets: [..]}.
bool readKeyframe(XmlRpc::XmlRpcValue& value, actuate::KeyframeSpec& spec, std::string& why) {
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    why = "is not a {time, pose | targets} map";
    return false;
  }
  if (!value.hasMember("time") || !toDouble(value["time"], spec.time)) {
    why = "has no numeric 'time'";
    return false;
  }
  if (value.hasMember("pose")) {
    if (value["pose"].getType() != XmlRpc::XmlRpcValue::TypeString) {
      why = "has a 'pose' that is not a string (quote labels: \"5\")";
      return false;
    }
    spec.pose = static_cast<std::string>(value["pose"]);
  }
  if (value.hasMember("targets") && !toTargets(value["targets"], spec.targets)) {
    why = "has 'targets' that are not numbers";
    return false;
  }
  if (spec.pose.empty() && spec.targets.empty()) {
    why = "has neither 'pose' nor 'targets'";
    return false;
  }
  return true;
}

// ~trajectories/<gesture>/<group>: a list of keyframes per gesture. Shape errors drop the
// gesture here; value checks (times, poses, counts, range) are buildTrajectory()'s.
actuate::TrajectorySpecs readTrajectories(const ros::NodeHandle& pnh, actuate::JointGroup group) {
  actuate::TrajectorySpecs specs;
  XmlRpc::XmlRpcValue tree;
  if (!pnh.getParam("trajectories", tree) || tree.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    ROS_WARN(
        "no gesture trajectories at %s (load config/trajectories.yaml): dynamic gestures will "
        "show their pose, if the pose table has one",
        pnh.resolveName("trajectories").c_str());
    return specs;
  }
  const char* group_name = actuate::jointGroupName(group);
  for (auto& [gesture, entry] : tree) {
    const std::string where = pnh.resolveName("trajectories/" + gesture + "/" + group_name);
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember(group_name)) {
      ROS_WARN("gesture '%s' has no %s; its %s will not move for it", gesture.c_str(),
               where.c_str(), group_name);
      continue;
    }
    XmlRpc::XmlRpcValue& list = entry[group_name];
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
      ROS_ERROR("%s is not a list of keyframes; gesture ignored", where.c_str());
      continue;
    }
    std::vector<actuate::KeyframeSpec> keyframes;
    std::string why;
    for (int k = 0; k < list.size(); ++k) {
      actuate::KeyframeSpec spec;
      if (!readKeyframe(list[k], spec, why)) {
        ROS_ERROR("%s keyframe %d %s; gesture ignored", where.c_str(), k, why.c_str());
        break;
      }
      keyframes.push_back(std::move(spec));
    }
    if (why.empty()) specs[gesture] = std::move(keyframes);
  }
  return specs;
}

// ~poses/<group>: a struct of label -> number (wrist) or list of numbers (hand). Shape errors
// are reported here; value checks (count, range) are the PoseTable's.
std::map<std::string, std::vector<double>> readPoses(const ros::NodeHandle& pnh,
                                                     actuate::JointGroup group) {
  std::map<std::string, std::vector<double>> poses;
  const std::string key = std::string("poses/") + actuate::jointGroupName(group);
  XmlRpc::XmlRpcValue tree;
  if (!pnh.getParam(key, tree) || tree.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    ROS_WARN(
        "no pose table at %s (load config/poses.yaml): only manual targets will move "
        "the %s",
        pnh.resolveName(key).c_str(), actuate::jointGroupName(group));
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

// The robot's joint limits from its URDF (~robot_description_file, else the robot_description
// parameter): each joint's soft limits become the command interval the channel clamps into.
// Without a URDF, or with a bad one (reported), commands are kept in [0,1] only.
void applyJointLimits(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, actuate::JointGroup group,
                      actuate::MotorChannel& channel) {
  const std::string& file = channel.config().robot_description_file;
  std::string xml;
  try {
    actuate::RobotJoints robot;
    if (!file.empty()) {
      robot = actuate::RobotJoints::load(file);
    } else if (nh.getParam("robot_description", xml)) {
      robot = actuate::RobotJoints::fromXml(xml, nh.resolveName("robot_description"));
    } else {
      ROS_WARN("no robot URDF (%s or %s): %s commands are kept in [0,1] only",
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
    ROS_INFO("%s joint limits from %s: %s", actuate::jointGroupName(group), robot.source().c_str(),
             text.c_str());
  } catch (const actuate::RobotJointsError& e) {
    ROS_ERROR("%s; %s commands are kept in [0,1] only", e.what(), actuate::jointGroupName(group));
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
    case Prediction::KIND_DYNAMIC: p.kind = actuate::PredictionKind::kDynamic; break;
    case Prediction::KIND_MANUAL: p.kind = actuate::PredictionKind::kManual; break;
    default: p.kind = actuate::PredictionKind::kStatic; break;
  }
  p.rejected = msg.rejected;
  p.targets.assign(msg.targets.begin(), msg.targets.end());
  p.stamp = msg.header.stamp.toSec();
  p.source_frame_id = msg.source_frame_id;
  return p;
}

}  // namespace

int runMotorNode(int argc, char** argv, const char* node_name, actuate::JointGroup group) {
  ros::init(argc, argv, node_name, ros::init_options::NoSigintHandler);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  actuate::MotorNodeConfig config = actuate::MotorNodeConfig::defaults(group);
  core::ParamTable table = config.params();
  for (const std::string& w : readParams(pnh, table, node_name).wrong_type)
    ROS_WARN("%s; using the default", w.c_str());
  // A motor node keeps running on a bad value: it warns and uses the default.
  for (const std::string& warning : config.sanitize()) ROS_WARN("%s", warning.c_str());

  actuate::PoseTable poses(group);
  poses.load(readPoses(pnh, group), rosLog);
  actuate::TrajectoryTable trajectories(group);
  trajectories.load(readTrajectories(pnh, group), poses, rosLog);
  ROS_INFO("%s: %zu poses, %zu gesture trajectories at %g Hz, port %s at %d baud, motors %s on "
           "start",
           node_name, poses.size(), trajectories.size(), config.trajectory_rate,
           config.port.c_str(), config.baud_rate,
           config.link.enabled_on_start ? "enabled" : "disabled");

  ros::Publisher written_pub = pnh.advertise<MotorCommand>("commands_written", 50);
  actuate::MotorChannel channel(
      config, std::move(poses), nullptr,
      [&written_pub](const actuate::WrittenFrame& w) { written_pub.publish(toMsg(w)); }, rosLog,
      [] { return ros::Time::now().toSec(); });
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
        ros::WallDuration(config.status_period),
        [&channel](const ros::WallTimerEvent&) { ROS_INFO("%s", channel.statusLine().c_str()); });

  // Playback: one short, non-blocking tick per sample period, on the same spinner thread as the
  // callbacks (the channel's mutex orders samples against new commands either way).
  ros::WallTimer trajectory_timer = pnh.createWallTimer(
      ros::WallDuration(1.0 / config.trajectory_rate),
      [&channel](const ros::WallTimerEvent&) { channel.tick(); });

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
