// Node-level fault injection (issue 15): a relay between the replay and the classifier that
// stamps one frame an hour in the future, later steps the clock 30 s back for the rest of the
// recording, and after it sends a hand with absurd (finite) coordinates. Before the fix one
// such frame made both recognition paths drop every later frame (2 of 10 postures), and the
// absurd hand was classified "5" and moved the motors.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/Bool.h>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/MotorCommand.h"
#include "sign_hand/Prediction.h"
#include "sign_hand/eval/session_score.h"

namespace {

std::mutex g_mutex;
std::vector<sign_hand::eval::TruthSpan> g_truth;
std::vector<sign_hand::Prediction> g_predictions;
std::size_t g_hand_written = 0, g_wrist_written = 0;
std::vector<std::string> g_classifier_log;
std::atomic<bool> g_done{false};
sign_hand::HandFrame g_last_valid;
long g_relayed = 0;
ros::Publisher g_frames_pub;
long g_future_at = 900, g_step_at = 1800;

void onRaw(const sign_hand::HandFrame::ConstPtr& m) {
  sign_hand::HandFrame f = *m;
  const long n = g_relayed++;
  if (n == g_future_at) f.header.stamp += ros::Duration(3600.0);  // one frame from the future
  if (n >= g_step_at) f.header.stamp -= ros::Duration(30.0);      // NTP steps the clock back
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (f.valid) g_last_valid = f;
  }
  g_frames_pub.publish(f);
}
void onTruth(const sign_hand::GroundTruth& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (m.kind != sign_hand::GroundTruth::KIND_DYNAMIC)
    g_truth.push_back({m.first_frame_id, m.last_frame_id,
                       m.kind == sign_hand::GroundTruth::KIND_STATIC ? m.label : std::string()});
}
void onPrediction(const sign_hand::Prediction& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_predictions.push_back(m);
}
void onHandWritten(const sign_hand::MotorCommand&) {
  std::lock_guard<std::mutex> lock(g_mutex);
  ++g_hand_written;
}
void onWristWritten(const sign_hand::MotorCommand&) {
  std::lock_guard<std::mutex> lock(g_mutex);
  ++g_wrist_written;
}
void onLog(const rosgraph_msgs::Log& m) {
  if (m.name != "/classifier") return;
  std::lock_guard<std::mutex> lock(g_mutex);
  g_classifier_log.push_back(m.msg);
}
void onDone(const std_msgs::Bool& m) { g_done = g_done || m.data; }

void spinFor(double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) ros::WallDuration(0.02).sleep();
}

TEST(StreamFaults, RecognitionResumesAfterAFutureStampAndAClockStepAndAbsurdFramesMoveNothing) {
  ros::NodeHandle nh, pnh("~");
  const double timeout = pnh.param("timeout", 120.0);
  g_future_at = pnh.param("future_stamp_at", 900);
  g_step_at = pnh.param("clock_step_at", 1800);
  g_frames_pub = nh.advertise<sign_hand::HandFrame>("/hand_data_static", 500);
  std::vector<ros::Subscriber> subs;
  // The replay starts when we subscribe to its frames: first the classifier must hear us.
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && g_frames_pub.getNumSubscribers() == 0 &&
         ros::WallTime::now() < connect_deadline)
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(g_frames_pub.getNumSubscribers(), 0u) << "the classifier never subscribed";
  subs.push_back(nh.subscribe("/ground_truth", 100, onTruth));
  subs.push_back(nh.subscribe("/position_hand", 100, onPrediction));
  subs.push_back(nh.subscribe("/hand_motor_node/commands_written", 500, onHandWritten));
  subs.push_back(nh.subscribe("/wrist_motor_node/commands_written", 500, onWristWritten));
  subs.push_back(nh.subscribe("/rosout", 500, onLog));
  subs.push_back(nh.subscribe("/leap_motion/replay_done", 1, onDone));
  subs.push_back(
      nh.subscribe("/raw/hand_data_static", 500, onRaw, ros::TransportHints().tcpNoDelay()));
  ros::AsyncSpinner spinner(2);
  spinner.start();

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && !g_done && ros::WallTime::now() < deadline) ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(g_done) << "the replay did not finish within " << timeout << " s";
  spinFor(2.0);  // the last postures through the classifier and the motor nodes

  std::vector<sign_hand::eval::RecognitionEvent> events;
  std::size_t hand_written_before, wrist_written_before, predictions_before;
  sign_hand::HandFrame last;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    ASSERT_GT(g_relayed, g_step_at) << "the recording is shorter than the faults' positions";
    for (const auto& p : g_predictions)
      events.push_back({p.source_frame_id, p.label, static_cast<bool>(p.rejected)});
    const sign_hand::eval::SessionScore s = sign_hand::eval::scoreSession(g_truth, events);
    ASSERT_GE(s.expected.size(), 10u);
    std::string expected, recognised;
    for (const auto& l : s.expected) expected += l + " ";
    for (const auto& l : s.recognised) recognised += l + " ";
    std::printf(
        "with a future stamp at frame %ld and a 30 s clock step at frame %ld: %d of %d postures\n",
        g_future_at, g_step_at, s.correct, static_cast<int>(s.expected.size()));
    EXPECT_GE(s.correct, 9) << "expected:   " << expected << "\nrecognised: " << recognised;
    bool warned = false;
    for (const auto& m : g_classifier_log)
      warned = warned || m.find("frame stream jumped") != std::string::npos;
    EXPECT_TRUE(warned) << "the discontinuity was not reported";
    hand_written_before = g_hand_written;
    wrist_written_before = g_wrist_written;
    predictions_before = g_predictions.size();
    last = g_last_valid;
  }
  ASSERT_TRUE(last.valid);

  // A still hand at 1e30 m (the 1e30 / 3e38 of the fault-injection run): 3 s of frames.
  sign_hand::HandFrame absurd = last;
  for (auto& v : absurd.palm_position) v *= 1e30f;
  for (auto& fi : absurd.fingers) {
    for (auto& v : fi.tip_position) v *= 1e30f;
    for (auto& v : fi.joints) v *= 1e30f;
    fi.tip_velocity = {0.0f, 0.0f, 0.0f};
  }
  absurd.palm_velocity = {0.0f, 0.0f, 0.0f};
  absurd.fingers[2].tip_position[1] = 3e38f;
  for (int i = 0; i < 360 && ros::ok(); ++i) {
    absurd.leap_frame_id = last.leap_frame_id + 1 + i;
    absurd.header.stamp = ros::Time::now();
    g_frames_pub.publish(absurd);
    ros::WallDuration(1.0 / 120.0).sleep();
  }
  spinFor(2.0);
  std::lock_guard<std::mutex> lock(g_mutex);
  EXPECT_EQ(g_predictions.size(), predictions_before) << "an absurd hand was classified";
  EXPECT_EQ(g_hand_written, hand_written_before) << "an absurd hand moved the fingers";
  EXPECT_EQ(g_wrist_written, wrist_written_before) << "an absurd hand moved the wrist";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stream_faults");
  return RUN_ALL_TESTS();
}
