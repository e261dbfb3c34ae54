// The recorder's dynamic mode from a bag (recorder_gestures_from_bag.test): this node is the
// operator. When the bag's ground truth starts a gesture span whose label is what the
// recorder is asking for, it presses ~start. At the end the file must hold one committed
// 30-frame sample per gesture, frames 0.2 s apart and inside the gesture's span, which the
// gesture training tools' grouping and pre-processing accept.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/gesture_samples.h"

namespace {

struct Operator {
  ros::Publisher start;
  std::string prompt_label;
  bool waiting = false;
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> spans;  // gesture -> first, last id
  std::vector<std::string> statuses, started;
  bool done = false;

  void onStatus(const std_msgs::String& m) {
    statuses.push_back(m.data);
    if (m.data.rfind("prompt: ", 0) == 0) {  // "prompt: [2/10] 'click' sample 1/1: ..."
      const std::size_t a = m.data.find("] '");
      const std::size_t b = m.data.find("' sample ", a);
      if (a != std::string::npos && b != std::string::npos) {
        prompt_label = m.data.substr(a + 3, b - a - 3);
        waiting = true;
      }
    }
  }
  void onTruth(const sign_hand::GroundTruth& m) {
    if (m.kind != sign_hand::GroundTruth::KIND_DYNAMIC) return;
    spans[m.label] = {m.first_frame_id, m.last_frame_id};
    if (waiting && m.label == prompt_label) {
      started.push_back(m.label);
      waiting = false;
      start.publish(std_msgs::Empty());
    }
  }
  void onDone(const std_msgs::Bool& m) { done = done || m.data; }
  void onFrame(const sign_hand::HandFrame&) {}
};

}  // namespace

TEST(RecorderGesturesFromBag, RecordsEachGestureOnce) {
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  const std::string path = pnh.param<std::string>("file", "");
  const double timeout = pnh.param("timeout", 150.0);
  ASSERT_FALSE(path.empty());
  const std::vector<std::string> gestures = {"grab", "click", "one", "four", "come",
                                             "no",   "good",  "ok",  "L",    "love"};

  Operator op;
  op.start = nh.advertise<std_msgs::Empty>("/recorder/start", 10);
  ros::Subscriber s1 = nh.subscribe("/recorder/status", 100, &Operator::onStatus, &op);
  ros::Subscriber s2 = nh.subscribe("/ground_truth", 100, &Operator::onTruth, &op);
  ros::Subscriber s3 =
      nh.subscribe("/hand_data_static", 10, &Operator::onFrame, &op);  // starts the replay
  ros::Subscriber s4 = nh.subscribe("/recorder/done", 1, &Operator::onDone, &op);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && !op.done && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.002).sleep();
  }
  std::string log;
  for (const auto& s : op.statuses)
    if (s.rfind("progress: ", 0) != 0) log += "  " + s + "\n";
  ASSERT_TRUE(op.done) << "the recorder did not finish; its status lines:\n" << log;
  EXPECT_EQ(op.started, gestures) << log;
  for (const auto& s : op.statuses) EXPECT_NE(s.rfind("refused: ", 0), 0u) << s;

  sign_hand::core::FrameFileReadResult r = sign_hand::core::readFrameFile(path);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(r.rows_uncommitted, 0u);
  ASSERT_EQ(r.frames.size(), 300u);
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const auto& f = r.frames[i];
    EXPECT_EQ(f.subject, "rostest");
    EXPECT_EQ(f.position, "free");
    EXPECT_EQ(f.label, gestures[i / 30]) << "row " << i;
    const auto span = op.spans.at(f.label);
    // The capture starts with the span and lasts 5.8 s; a gesture is 5.3-6 s long, so the
    // last frames may fall just after it.
    EXPECT_GE(f.frame.frame_id, span.first) << f.label;
    EXPECT_LE(f.frame.frame_id, span.second + 90) << f.label;
    if (i % 30 != 0) {
      EXPECT_NEAR(f.frame.stamp - r.frames[i - 1].frame.stamp, 0.2, 0.02) << "row " << i;
    }
  }
  const sign_hand::core::PreparedGestures p =
      sign_hand::core::prepareGestures(sign_hand::core::groupGestureRecordings(r.frames), gestures);
  EXPECT_EQ(p.recordings, 10u);
  EXPECT_EQ(p.data.size(), 10u) << (p.messages.empty() ? "" : p.messages.front());
  std::printf(
      "recorder_gestures_from_bag: %zu frames, %zu samples accepted by the gesture "
      "pre-processing\n",
      r.frames.size(), p.data.size());
  if (!pnh.param("keep_file", false)) std::remove(path.c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "recorder_gestures_from_bag");
  return RUN_ALL_TESTS();
}
