// enrol as a ROS node: prompts each posture of the base model (or ~labels) at each position,
// records ~seconds_per_posture of it from hand_data_static with the recorder's session
// (core/record/posture_session.h: refused blocks are asked again, accepted ones appended to
// ~file at once, a restart resumes), then adapts the base model to the signer from that file
// (eval/enrolment_files.h, the same path as `enrol --recording`) and writes it beside the
// base. ~status (std_msgs/String) carries every line, ~done (latched std_msgs/Bool) turns
// true once the model is written; ~start / ~stop as the recorder's.
#pragma once

#include <memory>
#include <string>

#include <ros/ros.h>
#include <std_msgs/Empty.h>

#include "sign_hand/HandFrame.h"
#include "sign_hand/eval/enrolment_files.h"
#include "sign_hand/record/posture_session.h"
#include "sign_hand/record/recording_file.h"
#include "sign_hand/ros/enrol_params.h"

namespace sign_hand {

class EnrolNode {
 public:
  // Throws std::exception (bad parameters, an unreadable model or file) with the reason.
  EnrolNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);

  bool finished() const { return done_; }
  int exitCode() const { return exit_code_; }

 private:
  void onFrame(const sign_hand::HandFrame::ConstPtr& msg);
  void onStart(const std_msgs::Empty::ConstPtr&);
  void onStop(const std_msgs::Empty::ConstPtr&);
  void handle(core::RecordEvents events);
  void status(const std::string& line);
  void enrol();  // the recording is complete: adapt and write the model
  eval::EnrolmentRequest request() const;

  EnrolNodeConfig config_;
  std::unique_ptr<core::RecordingFile> file_;
  std::unique_ptr<core::PostureSession> session_;
  ros::Subscriber frames_sub_, start_sub_, stop_sub_;
  ros::Publisher status_pub_, done_pub_;
  bool done_ = false;
  int exit_code_ = 0;
};

}  // namespace sign_hand
