// The recorder from a bag (recorder_from_bag.test): this node is the operator. It follows the
// recorder's prompts on ~status and the bag's /ground_truth, presses ~start once during the
// hand's entry (the recorder must refuse that block) and then, for each posture the recorder
// asks for, start_after_frames frames into the span where the bag's signer holds it. At the
// end the file must hold exactly one 100-frame block per digit, every frame from inside the
// span of its label, all committed, and train the posture pipeline.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/posture_dataset.h"

namespace {

struct Span {
  std::int64_t first = 0, last = 0;
};

struct Operator {
  ros::Publisher start;
  int start_after = 20;
  std::string prompt_label;  // the label of the recorder's last prompt
  bool waiting = false;      // a prompt came and no start has been sent for it
  bool pressed_during_entry = false;
  std::map<std::string, Span> spans;  // static spans of the bag, by label
  std::string span_label;             // the static span the frames are in ("" in a transition)
  std::int64_t span_first = 0;
  std::int64_t pressed_span = -1;  // the span a start was sent in
  std::vector<std::string> statuses;
  std::vector<std::string> started_labels;
  bool done = false;

  void press() {
    start.publish(std_msgs::Empty());
    waiting = false;
  }
  void onStatus(const std_msgs::String& m) {
    statuses.push_back(m.data);
    // "prompt: [3/10] '2' at 'centre': sign '2' ..."
    if (m.data.rfind("prompt: ", 0) == 0) {
      const std::size_t a = m.data.find("] '");
      const std::size_t b = m.data.find("' at '", a);
      if (a != std::string::npos && b != std::string::npos) {
        prompt_label = m.data.substr(a + 3, b - a - 3);
        waiting = true;
      }
    }
  }
  void onTruth(const sign_hand::GroundTruth& m) {
    if (m.kind == sign_hand::GroundTruth::KIND_STATIC) {
      spans[m.label] = {m.first_frame_id, m.last_frame_id};
      span_label = m.label;
      span_first = m.first_frame_id;
    } else {
      span_label.clear();
    }
  }
  void onFrame(const sign_hand::HandFrame& f) {
    if (!waiting) return;
    if (!pressed_during_entry) {  // the hand is only entering the view: a block to refuse
      pressed_during_entry = true;
      started_labels.push_back("(entry)");
      press();
      return;
    }
    if (!span_label.empty() && span_label == prompt_label && span_first != pressed_span &&
        f.leap_frame_id >= span_first + start_after) {
      pressed_span = span_first;
      started_labels.push_back(span_label);
      press();
    }
  }
  void onDone(const std_msgs::Bool& m) { done = done || m.data; }
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(RecorderFromBag, RecordsEveryDigitOnceAndRefusesTheEntry) {
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  const std::string path = pnh.param<std::string>("file", "");
  const int per_position = pnh.param("frames_per_position", 100);
  const double timeout = pnh.param("timeout", 90.0);
  ASSERT_FALSE(path.empty());

  Operator op;
  op.start_after = pnh.param("start_after_frames", 20);
  op.start = nh.advertise<std_msgs::Empty>("/recorder/start", 10);
  ros::Subscriber s1 = nh.subscribe("/recorder/status", 100, &Operator::onStatus, &op);
  ros::Subscriber s2 = nh.subscribe("/ground_truth", 100, &Operator::onTruth, &op);
  ros::Subscriber s3 = nh.subscribe("/hand_data_static", 2000, &Operator::onFrame, &op);
  ros::Subscriber s4 = nh.subscribe("/recorder/done", 1, &Operator::onDone, &op);

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && !op.done && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.001).sleep();
  }
  std::string log;
  for (const auto& s : op.statuses) log += "  " + s + "\n";
  ASSERT_TRUE(op.done) << "the recorder did not finish; its status lines:\n" << log;

  // The entry block was refused, with the reasons, and asked again; no other block was.
  int refused = 0;
  for (const auto& s : op.statuses) {
    if (s.rfind("refused: ", 0) != 0) continue;
    ++refused;
    EXPECT_NE(s.find("[1/10] '0' at 'centre': refused, "), std::string::npos) << s;
    EXPECT_NE(s.find("not_valid="), std::string::npos) << s;
  }
  EXPECT_EQ(refused, 1) << log;
  const std::vector<std::string> expected_starts = {"(entry)", "0", "1", "2", "3", "4",
                                                    "5",       "6", "7", "8", "9"};
  EXPECT_EQ(op.started_labels, expected_starts);
  EXPECT_NE(op.statuses.back().find("finished: subject 'rostest': all 10 blocks are recorded"),
            std::string::npos)
      << op.statuses.back();

  // The file: committed blocks only, each inside its label's span of the bag.
  sign_hand::core::FrameFileReadResult r = sign_hand::core::readFrameFile(path);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(r.rows_dropped, 0u);
  EXPECT_EQ(r.rows_uncommitted, 0u);
  EXPECT_FALSE(r.torn_last_line);
  ASSERT_EQ(r.frames.size(), 10u * per_position);
  std::map<std::string, int> per_label;
  for (const auto& f : r.frames) {
    EXPECT_EQ(f.subject, "rostest");
    EXPECT_EQ(f.position, "centre");
    EXPECT_EQ(f.sample, 0);
    ++per_label[f.label];
    const auto it = op.spans.find(f.label);
    ASSERT_NE(it, op.spans.end()) << f.label;
    EXPECT_GE(f.frame.frame_id, it->second.first) << "label " << f.label;
    EXPECT_LE(f.frame.frame_id, it->second.last) << "label " << f.label;
  }
  EXPECT_EQ(per_label.size(), 10u);
  for (const auto& [label, n] : per_label) EXPECT_EQ(n, per_position) << label;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(count(text.str(), "\n#@block-begin static subject=rostest"), 10);
  EXPECT_EQ(count(text.str(), "\n#@block-end rows=100 crc32="), 10);

  // What the training tool does with it.
  sign_hand::core::PostureDatasetReport report;
  const sign_hand::core::PostureDataset data =
      sign_hand::core::buildPostureDataset(r.frames, {}, {}, &report);
  EXPECT_EQ(data.class_names.size(), 10u);
  const std::vector<std::size_t> counts = data.classCounts();
  for (std::size_t c = 0; c < counts.size(); ++c)
    EXPECT_GE(counts[c], 3u) << "class " << data.class_names[c];
  std::printf("recorder_from_bag: %zu frames in %zu blocks -> %zu training vectors (%s)\n",
              r.frames.size(), per_label.size(), data.size(), report.summary().c_str());
  if (!pnh.param("keep_file", false)) std::remove(path.c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "recorder_from_bag");
  return RUN_ALL_TESTS();
}
