// robot_joint_states: robot B's joint angles from the commands its motor nodes actually wrote,
// as sensor_msgs/JointState for robot_state_publisher (launch/view_robot.launch, rviz). The
// command -> angle mapping is the URDF's (sign_hand::actuate::RobotJoints): a finger's 1 is
// its actuated joint's lower limit (open), 0 its upper (closed); the wrist's 0..1 its roll
// joint's lower..upper limit. Parameters are documented in config/robot_joint_states.yaml.
//
//   sub  ~hand_topic, ~wrist_topic   sign_hand/MotorCommand (the motor nodes' ~commands_written)
//   pub  joint_states                sensor_msgs/JointState: wrist_roll, each finger's actuated
//                                    joint and its mimic joints (robot_state_publisher 1.15
//                                    computes mimics too; publishing them keeps other readers,
//                                    e.g. rviz's joint list or rqt_plot, complete)
//   params ~robot_description_file (else robot_description), ~publish_rate, ~initial_hand,
//          ~initial_wrist, ~only_acknowledged
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <array>
#include <mutex>
#include <string>
#include <vector>

#include "sign_hand/MotorCommand.h"
#include "sign_hand/actuate/robot_joints.h"

namespace {

namespace actuate = sign_hand::actuate;
using sign_hand::core::kFingerCount;

class JointStatePublisher {
 public:
  JointStatePublisher(actuate::RobotJoints robot, std::array<double, kFingerCount> hand,
                      double wrist, bool only_acknowledged, ros::Publisher pub)
      : robot_(std::move(robot)),
        hand_(hand),
        wrist_(wrist),
        only_acknowledged_(only_acknowledged),
        pub_(std::move(pub)) {}

  void onHand(const sign_hand::MotorCommand& msg) {
    if (!moved(msg)) return;
    if (msg.targets.size() != static_cast<std::size_t>(kFingerCount)) {
      ROS_ERROR_THROTTLE(5.0, "hand command with %zu targets ignored (the hand has 5)",
                         msg.targets.size());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    for (int f = 0; f < kFingerCount; ++f) hand_[f] = msg.targets[f];
    publishLocked();
  }

  void onWrist(const sign_hand::MotorCommand& msg) {
    if (!moved(msg)) return;
    if (msg.targets.size() != 1) {
      ROS_ERROR_THROTTLE(5.0, "wrist command with %zu targets ignored (the wrist has 1)",
                         msg.targets.size());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    wrist_ = msg.targets[0];
    publishLocked();
  }

  void publish() {
    std::lock_guard<std::mutex> lock(mutex_);
    publishLocked();
  }

 private:
  // A frame the board did not take (no ACK) or took with torque off did not move the hand.
  bool moved(const sign_hand::MotorCommand& msg) const {
    return msg.enabled && (msg.acknowledged || !only_acknowledged_);
  }

  void publishLocked() {
    const actuate::RobotJointPositions js = robot_.jointPositions(hand_, wrist_);
    sensor_msgs::JointState msg;
    msg.header.stamp = ros::Time::now();
    msg.name = js.names;
    msg.position = js.positions;
    pub_.publish(msg);
  }

  actuate::RobotJoints robot_;
  std::mutex mutex_;
  std::array<double, kFingerCount> hand_;
  double wrist_;
  bool only_acknowledged_;
  ros::Publisher pub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "robot_joint_states");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  std::string file, xml, hand_topic, wrist_topic;
  pnh.param<std::string>("robot_description_file", file, "");
  pnh.param<std::string>("hand_topic", hand_topic, "hand_motor_node/commands_written");
  pnh.param<std::string>("wrist_topic", wrist_topic, "wrist_motor_node/commands_written");
  double rate = 10.0, wrist = 0.5;
  pnh.param("publish_rate", rate, rate);
  pnh.param("initial_wrist", wrist, wrist);
  bool only_acknowledged = true;
  pnh.param("only_acknowledged", only_acknowledged, only_acknowledged);
  std::vector<double> initial_hand;
  pnh.param("initial_hand", initial_hand, std::vector<double>(kFingerCount, 1.0));
  if (initial_hand.size() != static_cast<std::size_t>(kFingerCount)) {
    ROS_ERROR("%s has %zu values, the hand needs 5; using an open hand",
              pnh.resolveName("initial_hand").c_str(), initial_hand.size());
    initial_hand.assign(kFingerCount, 1.0);
  }
  std::array<double, kFingerCount> hand{};
  for (int f = 0; f < kFingerCount; ++f) hand[f] = initial_hand[f];

  actuate::RobotJoints robot;
  try {
    if (!file.empty())
      robot = actuate::RobotJoints::load(file);
    else if (nh.getParam("robot_description", xml))
      robot = actuate::RobotJoints::fromXml(xml, nh.resolveName("robot_description"));
    else {
      ROS_FATAL("no robot URDF: set %s or %s (launch/view_robot.launch does)",
                pnh.resolveName("robot_description_file").c_str(),
                nh.resolveName("robot_description").c_str());
      return 1;
    }
  } catch (const actuate::RobotJointsError& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  ROS_INFO("robot_joint_states: %s; commands from %s and %s", robot.source().c_str(),
           hand_topic.c_str(), wrist_topic.c_str());

  JointStatePublisher node(std::move(robot), hand, wrist, only_acknowledged,
                           nh.advertise<sensor_msgs::JointState>("joint_states", 10));
  ros::Subscriber hand_sub = nh.subscribe<sign_hand::MotorCommand>(
      hand_topic, 20, [&node](const sign_hand::MotorCommand::ConstPtr& m) { node.onHand(*m); });
  ros::Subscriber wrist_sub = nh.subscribe<sign_hand::MotorCommand>(
      wrist_topic, 20, [&node](const sign_hand::MotorCommand::ConstPtr& m) { node.onWrist(*m); });
  // Republished at a steady rate, so a late rviz or robot_state_publisher gets the pose.
  ros::WallTimer timer;
  if (rate > 0.0)
    timer = nh.createWallTimer(ros::WallDuration(1.0 / rate),
                               [&node](const ros::WallTimerEvent&) { node.publish(); });
  node.publish();
  ros::spin();
  return 0;
}
