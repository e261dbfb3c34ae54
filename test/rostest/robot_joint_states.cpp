// Node-level test of robot B's view (view_robot.launch, headless): manual commands to the
// motor nodes -> ~commands_written -> robot_joint_states -> /joint_states ->
// robot_state_publisher -> /tf. The fingertip is composed from /tf and /tf_static and compared
// with the URDF's forward kinematics at the commanded pose; every wait is a deadline.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "command_topics.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/sim/robot_hand.h"

namespace {

namespace sim = sign_hand::sim;
using sign_hand_test::waitFor;

// The latest transform of every child frame, from /tf and /tf_static.
class TfRecord {
 public:
  void add(const tf2_msgs::TFMessage& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& t : msg.transforms) {
      Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
      x.translation() = Eigen::Vector3d(t.transform.translation.x, t.transform.translation.y,
                                        t.transform.translation.z);
      x.linear() = Eigen::Quaterniond(t.transform.rotation.w, t.transform.rotation.x,
                                      t.transform.rotation.y, t.transform.rotation.z)
                       .toRotationMatrix();
      links_[t.child_frame_id] = {t.header.frame_id, x};
    }
  }
  // `child` in `root`'s frame, if every link between them has been seen.
  std::optional<Eigen::Isometry3d> lookup(const std::string& root, std::string child) {
    std::lock_guard<std::mutex> lock(mutex_);
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    for (int depth = 0; child != root; ++depth) {
      const auto it = links_.find(child);
      if (it == links_.end() || depth > 20) return std::nullopt;
      x = it->second.second * x;
      child = it->second.first;
    }
    return x;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> links_;
};

TfRecord g_tf;
std::mutex g_js_mutex;
sensor_msgs::JointState g_js;

void onTf(const tf2_msgs::TFMessage::ConstPtr& m) { g_tf.add(*m); }
void onJointStates(const sensor_msgs::JointState::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_js_mutex);
  g_js = *m;
}

double jointPosition(const std::string& name) {
  std::lock_guard<std::mutex> lock(g_js_mutex);
  for (std::size_t i = 0; i < g_js.name.size() && i < g_js.position.size(); ++i)
    if (g_js.name[i] == name) return g_js.position[i];
  return std::nan("");
}

sign_hand::Prediction manual(const std::vector<float>& targets) {
  sign_hand::Prediction p;
  p.header.stamp = ros::Time::now();
  p.kind = sign_hand::Prediction::KIND_MANUAL;
  p.targets = targets;
  return p;
}

bool tipNear(const std::string& finger, const Eigen::Vector3d& expected) {
  const auto x = g_tf.lookup("palm", finger + "_tip");
  return x && (x->translation() - expected).norm() < 1e-3;
}

TEST(RobotJointStates, FingertipAndWristTfFollowTheCommandsWritten) {
  ros::NodeHandle nh, pnh("~");
  std::string urdf;
  ASSERT_TRUE(pnh.getParam("urdf", urdf));
  const sim::RobotHand robot = sim::RobotHand::load(urdf);
  auto tip = [&](const std::array<double, 5>& hand, int finger) {
    return Eigen::Vector3d(robot.model().forward(robot.pose(hand))[finger][sign_hand::core::kTip]);
  };

  ros::Subscriber tf_sub = nh.subscribe("/tf", 200, onTf);
  ros::Subscriber static_sub = nh.subscribe("/tf_static", 10, onTf);
  ros::Subscriber js_sub = nh.subscribe("/joint_states", 50, onJointStates);
  ros::Publisher hand_pub = nh.advertise<sign_hand::Prediction>("/position_hand", 10);
  ros::Publisher wrist_pub = nh.advertise<sign_hand::Prediction>("/position_wrist", 10);
  ASSERT_TRUE(waitFor(
      [&] { return hand_pub.getNumSubscribers() > 0 && wrist_pub.getNumSubscribers() > 0; }, 30.0));

  // Before any command: the configured open hand (config/robot_joint_states.yaml).
  const int index = static_cast<int>(sign_hand::core::FingerType::kIndex);
  const int thumb = static_cast<int>(sign_hand::core::FingerType::kThumb);
  ASSERT_TRUE(waitFor(
      [&] {
        return tipNear("index", tip({1, 1, 1, 1, 1}, index));
      },
      30.0))
      << "no tf chain palm -> index_tip for the open hand";

  // Index and thumb closed: their tips move to the URDF's closed pose, mimics included.
  hand_pub.publish(manual({0, 0, 1, 1, 1}));
  EXPECT_TRUE(waitFor([&] {
    return tipNear("index", tip({0, 0, 1, 1, 1}, index)) &&
           tipNear("thumb", tip({0, 0, 1, 1, 1}, thumb));
  })) << "index/thumb tip tf did not follow the command";
  const auto open_tip = tip({1, 1, 1, 1, 1}, index);
  EXPECT_GT((tip({0, 0, 1, 1, 1}, index) - open_tip).norm(), 0.05);  // a real move, not noise
  const sim::ActuatedJoint& ij = robot.finger(index);
  EXPECT_NEAR(jointPosition("index_mcp_flexion"), ij.limit.upper, 1e-6);
  EXPECT_NEAR(jointPosition("index_dip"), ij.mimics[1].multiplier * ij.limit.upper, 1e-6);

  // Wrist to +45 deg: the palm rolls about the forearm axis.
  wrist_pub.publish(manual({1.0}));
  EXPECT_TRUE(waitFor([&] {
    const auto palm = g_tf.lookup("forearm", "palm");
    return palm && std::fabs(Eigen::AngleAxisd(palm->rotation()).angle() - M_PI / 4) < 1e-3;
  })) << "wrist_roll tf did not reach +45 deg";
  EXPECT_NEAR(jointPosition("wrist_roll"), M_PI / 4, 1e-3);

  // Open again.
  hand_pub.publish(manual({1, 1, 1, 1, 1}));
  EXPECT_TRUE(waitFor([&] { return tipNear("index", open_tip); }));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "robot_joint_states_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
