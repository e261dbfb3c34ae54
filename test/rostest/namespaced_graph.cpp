// The graph under a namespace (test/rostest/namespaced_graph.test). Runs in /left_hand, so every
// relative name below resolves there; every wait is a generous deadline, never a timing assertion.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Vector3.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "command_topics.h"
#include "diagnostics_log.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/Prediction.h"

namespace {

using sign_hand_test::waitFor;

std::mutex g_mutex;
std::map<double, sign_hand::HandFrame> g_frames;  // by stamp
std::vector<visualization_msgs::MarkerArray> g_markers;
std::vector<sign_hand::Prediction> g_predictions;
sign_hand_test::DiagnosticsLog g_diagnostics;
std::size_t g_written = 0;

void onFrame(const sign_hand::HandFrame::ConstPtr& f) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_frames[f->header.stamp.toSec()] = *f;
}
void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_markers.push_back(*m);
}
void onPrediction(const sign_hand::Prediction::ConstPtr& p) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_predictions.push_back(*p);
}
void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) { g_diagnostics.add(*m); }
void onWritten(const sign_hand::MotorCommand::ConstPtr&) {
  std::lock_guard<std::mutex> lock(g_mutex);
  ++g_written;
}

bool okSeen(const std::string& part) {
  return g_diagnostics.seen(part, diagnostic_msgs::DiagnosticStatus::OK);
}

TEST(NamespacedGraph, LeapMountInTf) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string error;
  ASSERT_TRUE(
      buffer.canTransform("base_link", "left_leap", ros::Time(0), ros::Duration(20.0), &error))
      << error;
  const geometry_msgs::TransformStamped t =
      buffer.lookupTransform("base_link", "left_leap", ros::Time(0));
  EXPECT_NEAR(t.transform.translation.x, 0.4, 1e-9);
  EXPECT_NEAR(t.transform.translation.y, 0.1, 1e-9);
  EXPECT_NEAR(t.transform.translation.z, 0.75, 1e-9);
  // Leap axes (x right, y up, z toward the user) with the device yawed +90 deg about the base's
  // z: up stays up; toward the user (-x of the REP 103 device frame) becomes -y of the base; the
  // user's right (-y of the device frame) becomes +x of the base.
  const auto& q = t.transform.rotation;
  const tf2::Quaternion rotation(q.x, q.y, q.z, q.w);
  auto apply = [&](double x, double y, double z) {  // a direction: rotation only
    const tf2::Vector3 v = tf2::quatRotate(rotation, tf2::Vector3(x, y, z));
    return std::vector<double>{v.x(), v.y(), v.z()};
  };
  const auto up = apply(0, 1, 0), toward = apply(0, 0, 1), right = apply(1, 0, 0);
  EXPECT_NEAR(up[2], 1.0, 1e-6);
  EXPECT_NEAR(toward[1], -1.0, 1e-6);
  EXPECT_NEAR(right[0], 1.0, 1e-6);
  // The REP 103-aligned child is the mounting pose itself.
  const geometry_msgs::TransformStamped r =
      buffer.lookupTransform("base_link", "left_leap_rep103", ros::Time(0), ros::Duration(5.0));
  const double yaw = 2.0 * std::atan2(r.transform.rotation.z, r.transform.rotation.w);
  EXPECT_NEAR(yaw, M_PI / 2, 1e-6);
  EXPECT_NEAR(r.transform.rotation.x, 0.0, 1e-9);
  EXPECT_NEAR(r.transform.rotation.y, 0.0, 1e-9);
}

TEST(NamespacedGraph, RecognisesInsideTheNamespaceOnly) {
  ASSERT_TRUE(waitFor(
      [] {
        std::lock_guard<std::mutex> lock(g_mutex);
        return !g_predictions.empty() && g_written > 0;
      },
      40.0))
      << "no prediction on /left_hand/position_hand or no command written";
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  const std::set<std::string> shared = {"/rosout", "/rosout_agg", "/diagnostics", "/tf_static",
                                        "/tf"};
  for (const auto& t : topics)
    EXPECT_TRUE(t.name.rfind("/left_hand/", 0) == 0 || shared.count(t.name))
        << t.name << " is outside the namespace";
}

TEST(NamespacedGraph, MarkersMatchTheReplayedFrames) {
  ASSERT_TRUE(waitFor(
      [] {
        std::lock_guard<std::mutex> lock(g_mutex);
        for (const auto& m : g_markers)
          if (m.markers.size() == 4 && m.markers[0].action == visualization_msgs::Marker::ADD &&
              g_frames.count(m.markers[0].header.stamp.toSec()))
            return true;
        return false;
      },
      30.0))
      << "no marker set for a valid replayed frame";
  std::lock_guard<std::mutex> lock(g_mutex);
  std::size_t checked = 0;
  for (const auto& m : g_markers) {
    ASSERT_EQ(m.markers.size(), 4u);  // palm, joints, bones, label
    const auto it = g_frames.find(m.markers[0].header.stamp.toSec());
    if (it == g_frames.end() || !it->second.valid) continue;
    const sign_hand::HandFrame& f = it->second;
    const auto& palm = m.markers[0];
    EXPECT_EQ(palm.header.frame_id, "left_leap");
    EXPECT_EQ(palm.type, visualization_msgs::Marker::SPHERE);
    EXPECT_NEAR(palm.pose.position.x, f.palm_position[0], 1e-6);
    EXPECT_NEAR(palm.pose.position.y, f.palm_position[1], 1e-6);
    EXPECT_NEAR(palm.pose.position.z, f.palm_position[2], 1e-6);
    const auto& joints = m.markers[1];
    ASSERT_EQ(joints.points.size(), 25u);
    for (int finger = 0; finger < 5; ++finger)
      for (int j = 0; j < 5; ++j) {
        const auto& p = joints.points[5 * finger + j];
        EXPECT_NEAR(p.x, f.fingers[finger].joints[3 * j], 1e-6);
        EXPECT_NEAR(p.y, f.fingers[finger].joints[3 * j + 1], 1e-6);
        EXPECT_NEAR(p.z, f.fingers[finger].joints[3 * j + 2], 1e-6);
      }
    EXPECT_EQ(m.markers[2].type, visualization_msgs::Marker::LINE_LIST);
    EXPECT_EQ(m.markers[2].points.size(), 2u * (20 + 3 + 1));
    EXPECT_EQ(m.markers[3].type, visualization_msgs::Marker::TEXT_VIEW_FACING);
    ++checked;
  }
  EXPECT_GT(checked, 0u);
  // Bounded: at most ~max_rate (15 Hz) marker sets while frames came at about 120 per second.
  EXPECT_LT(g_markers.size() * 4, g_frames.size())
      << g_markers.size() << " marker sets for " << g_frames.size() << " frames";
}

TEST(NamespacedGraph, EveryNodeOnDiagnostics) {
  EXPECT_TRUE(waitFor([] { return okSeen("classifier"); }, 20.0));
  EXPECT_TRUE(waitFor([] { return okSeen("leap_motion"); }, 20.0));
  EXPECT_TRUE(waitFor([] { return okSeen("hand_motor_node"); }, 20.0));
  EXPECT_TRUE(waitFor([] { return okSeen("wrist_motor_node"); }, 20.0));
}

TEST(NamespacedGraph, RejectionThresholdRetunedLive) {
  // A posture accepted at the model's threshold (0.8) ...
  ASSERT_TRUE(waitFor(
      [] {
        std::lock_guard<std::mutex> lock(g_mutex);
        for (const auto& p : g_predictions)
          if (!p.rejected) return true;
        return false;
      },
      40.0));
  // ... then a threshold no probability reaches: every later posture is rejected.
  ASSERT_TRUE(ros::service::waitForService("classifier/set_parameters", 10000));
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter threshold;
  threshold.name = "rejection_threshold";
  threshold.value = 1.0;
  srv.request.config.doubles.push_back(threshold);
  std::size_t before = 0;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    before = g_predictions.size();
  }
  ASSERT_TRUE(ros::service::call("classifier/set_parameters", srv));
  ASSERT_TRUE(waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(g_mutex);
        return g_predictions.size() > before + 1;
      },
      40.0))
      << "no posture after the change";
  std::lock_guard<std::mutex> lock(g_mutex);
  // The first may have been decided before the change arrived; the rest come after it.
  for (std::size_t i = before + 1; i < g_predictions.size(); ++i)
    EXPECT_TRUE(g_predictions[i].rejected)
        << g_predictions[i].label << " " << g_predictions[i].confidence;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "namespaced_graph_test");
  ros::NodeHandle nh;  // in /left_hand: relative names resolve there
  ros::Subscriber frames = nh.subscribe("hand_data_static", 2000, onFrame);
  ros::Subscriber markers = nh.subscribe("hand_markers", 200, onMarkers);
  ros::Subscriber predictions = nh.subscribe("position_hand", 50, onPrediction);
  ros::Subscriber diagnostics = nh.subscribe("/diagnostics", 200, onDiagnostics);
  ros::Subscriber written = nh.subscribe("hand_motor_node/commands_written", 200, onWritten);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
