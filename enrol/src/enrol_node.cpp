#include "enrol_node.h"

#include <exception>
#include <vector>

#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/enrolment_files.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/ros/param_reader.h"

namespace sign_hand {

using core::RecordEventKind;

EnrolNode::EnrolNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  core::ParamTable table = config_.params();
  readParamsOrThrow(pnh, table, "enrol");
  // The name, the output path, the base model and (SVM) its training files, before anyone
  // signs; the model's classes are the prompts.
  const std::vector<std::string> classes = eval::checkEnrolmentRequest(request());
  const core::PostureSessionConfig session = config_.session(classes);
  core::checkPostureSessionConfig(session);
  file_ = std::make_unique<core::RecordingFile>(
      config_.file, config_.name,
      std::vector<std::string>{
          "recorded by sign_hand enrol for " + config_.model,
          "raw Leap frames, SI units, columns in datasets/README.md; one #@block per accepted "
          "(label, position)"});
  session_ = std::make_unique<core::PostureSession>(session, file_->counts());
  if (!file_->recovery().message.empty()) ROS_WARN("enrol: %s", file_->recovery().message.c_str());
  ROS_INFO(
      "enrol: signer '%s', base model %s, %g s per posture (%d frames at each of %zu "
      "positions), recording %s",
      config_.name.c_str(), config_.model.c_str(), config_.seconds_per_posture,
      session.frames_per_position, session.positions.size(), config_.file.c_str());

  status_pub_ = pnh.advertise<std_msgs::String>("status", 50, /*latch=*/true);
  done_pub_ = pnh.advertise<std_msgs::Bool>("done", 1, /*latch=*/true);
  std_msgs::Bool done;
  done.data = false;
  done_pub_.publish(done);
  start_sub_ = pnh.subscribe("start", 10, &EnrolNode::onStart, this);
  stop_sub_ = pnh.subscribe("stop", 10, &EnrolNode::onStop, this);
  frames_sub_ = nh.subscribe("hand_data_static", config_.queue_size, &EnrolNode::onFrame, this,
                             ros::TransportHints().tcpNoDelay());
  handle(session_->begin());
}

void EnrolNode::onFrame(const sign_hand::HandFrame::ConstPtr& msg) {
  if (!done_ && !session_->finished()) handle(session_->onFrame(fromMsg(*msg)));
}

void EnrolNode::onStart(const std_msgs::Empty::ConstPtr&) {
  if (!done_) handle(session_->onStart());
}

void EnrolNode::onStop(const std_msgs::Empty::ConstPtr&) {
  if (!done_) handle(session_->onStop());
}

void EnrolNode::status(const std::string& line) {
  std_msgs::String s;
  s.data = line;
  status_pub_.publish(s);
}

void EnrolNode::handle(core::RecordEvents events) {
  for (core::RecordEvent& ev : events) {
    if (ev.kind == RecordEventKind::kAccepted) {
      try {
        file_->append(ev);
      } catch (const std::exception& e) {
        ROS_FATAL("enrol: %s; stopping (the file keeps every sample accepted before)", e.what());
        done_ = true;
        exit_code_ = 1;
        ros::shutdown();
        return;
      }
    }
    if (ev.kind == RecordEventKind::kRefused || ev.kind == RecordEventKind::kCancelled)
      ROS_WARN("enrol: %s", ev.text.c_str());
    else
      ROS_INFO("enrol: %s%s", ev.kind == RecordEventKind::kPrompt ? ">>> " : "", ev.text.c_str());
    status(std::string(core::recordEventKindName(ev.kind)) + ": " + ev.text);
    if (ev.kind == RecordEventKind::kFinished) enrol();
  }
}

eval::EnrolmentRequest EnrolNode::request() const {
  eval::EnrolmentRequest req;
  req.model = config_.model;
  req.recordings = {config_.file};
  req.name = config_.name;
  req.base_train = config_.base_train;
  req.out = config_.out;
  req.signer_preprocessing.max_speed = config_.max_speed;
  req.options.signer_share = config_.signer_share;
  req.options.target_frr = config_.target_frr;
  return req;
}

void EnrolNode::enrol() {
  try {
    const eval::EnrolmentReport r = eval::enrolFromFiles(request());
    for (const std::string& line : r.lines) {
      ROS_INFO("enrol: %s", line.c_str());
      status("enrol: " + line);
    }
  } catch (const std::exception& e) {
    // The recording stays: `enrol --recording` can be run on it once the cause is fixed.
    ROS_ERROR("enrol: %s (the recording %s is kept)", e.what(), config_.file.c_str());
    status(std::string("failed: ") + e.what());
    exit_code_ = 2;
  }
  done_ = true;
  std_msgs::Bool done;
  done.data = exit_code_ == 0;
  done_pub_.publish(done);
  if (config_.exit_when_done) ros::shutdown();
}

}  // namespace sign_hand
