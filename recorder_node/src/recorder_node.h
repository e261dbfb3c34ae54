// recorder_node: the topic glue around core/record. Frames from /hand_data_static (static
// mode) or /hand_data_dynamic (dynamic mode) and the operator's ~start / ~stop
// (std_msgs/Empty) go to the session; its events are printed (and published on ~status as
// "<kind>: <text>"), and accepted samples are appended to ~file before the next frame is
// handled. ~done (latched std_msgs/Bool) turns true when everything is recorded.
#pragma once

#include <memory>
#include <string>

#include <ros/ros.h>
#include <std_msgs/Empty.h>

#include "sign_hand/HandFrame.h"
#include "sign_hand/record/recording_file.h"
#include "sign_hand/record/recording_session.h"

namespace sign_hand {

class RecorderNode {
 public:
  // Throws std::exception (bad parameters, an unreadable file) with the reason.
  RecorderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~RecorderNode();

  bool finished() const { return session_->finished(); }
  int exitCode() const { return exit_code_; }

 private:
  void onFrame(const sign_hand::HandFrame::ConstPtr& msg);
  void onStart(const std_msgs::Empty::ConstPtr&);
  void onStop(const std_msgs::Empty::ConstPtr&);
  void handle(core::RecordEvents events);

  std::string mode_;
  bool exit_when_done_ = true;
  std::unique_ptr<core::RecordingFile> file_;
  std::unique_ptr<core::RecordingSession> session_;
  ros::Subscriber frames_sub_, start_sub_, stop_sub_;
  ros::Publisher status_pub_, done_pub_;
  int exit_code_ = 0;
  bool failed_ = false;
};

}  // namespace sign_hand
