#include "recorder_node.h"

#include <ctime>
#include <stdexcept>
#include <vector>

#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include "sign_hand/record/gesture_capture.h"
#include "sign_hand/record/posture_session.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/ros/param_reader.h"
#include "sign_hand/ros/recorder_params.h"

namespace sign_hand {
namespace {

using core::RecordEventKind;

std::string utcNow() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

RecorderNode::RecorderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  RecorderNodeConfig config;
  core::ParamTable table = config.params();
  readParamsOrThrow(pnh, table, "recorder");
  config.deriveShared();
  mode_ = config.mode;
  const std::string& subject = config.subject;
  const std::string& path = config.file;
  exit_when_done_ = config.exit_when_done;

  if (mode_ == "static") {
    const core::PostureSessionConfig& c = config.posture;
    core::checkPostureSessionConfig(c);  // before touching the file
    file_ = std::make_unique<core::RecordingFile>(
        path, subject,
        std::vector<std::string>{
            "recorded by sign_hand recorder (static postures, thesis 4.1), started " + utcNow(),
            "raw Leap frames, SI units, columns in datasets/README.md; one #@block per accepted "
            "(label, position)"});
    session_ = std::make_unique<core::PostureSession>(c, file_->counts());
  } else {
    const core::GestureCaptureConfig& c = config.gesture;
    core::checkGestureCaptureConfig(c);
    file_ = std::make_unique<core::RecordingFile>(
        path, subject,
        std::vector<std::string>{
            "recorded by sign_hand recorder (dynamic gestures, thesis 5.1), started " + utcNow(),
            "raw Leap frames, SI units, columns in datasets/README.md; one #@block per accepted "
            "sample"});
    session_ = std::make_unique<core::GestureCapture>(c, file_->counts());
  }

  if (!file_->recovery().message.empty())
    ROS_WARN("recorder: %s", file_->recovery().message.c_str());
  for (const std::string& e : file_->readErrors())
    ROS_WARN("recorder: reading the file: %s", e.c_str());
  ROS_INFO("recorder: %s mode, subject '%s', file %s (%zu readable frames already in it)",
           mode_.c_str(), subject.c_str(), path.c_str(), file_->framesInFile());

  status_pub_ = pnh.advertise<std_msgs::String>("status", 50, /*latch=*/true);
  done_pub_ = pnh.advertise<std_msgs::Bool>("done", 1, /*latch=*/true);
  std_msgs::Bool done;
  done.data = false;
  done_pub_.publish(done);
  start_sub_ = pnh.subscribe("start", 10, &RecorderNode::onStart, this);
  stop_sub_ = pnh.subscribe("stop", 10, &RecorderNode::onStop, this);
  const std::string topic = mode_ == "static" ? "hand_data_static" : "hand_data_dynamic";
  frames_sub_ = nh.subscribe(topic, config.queue_size, &RecorderNode::onFrame, this,
                             ros::TransportHints().tcpNoDelay());
  handle(session_->begin());
}

RecorderNode::~RecorderNode() {
  if (file_)
    ROS_INFO(
        "recorder: stopped; this session appended %zu samples (%zu frames) to %s, %zu refused; the "
        "file "
        "holds every accepted sample, run again to resume",
        file_->appendedBlocks(), file_->appendedFrames(), file_->path().c_str(),
        session_ ? session_->refused() : 0);
}

void RecorderNode::onFrame(const sign_hand::HandFrame::ConstPtr& msg) {
  if (failed_ || session_->finished()) return;
  handle(session_->onFrame(fromMsg(*msg)));
}

void RecorderNode::onStart(const std_msgs::Empty::ConstPtr&) {
  if (!failed_) handle(session_->onStart());
}

void RecorderNode::onStop(const std_msgs::Empty::ConstPtr&) {
  if (!failed_) handle(session_->onStop());
}

void RecorderNode::handle(core::RecordEvents events) {
  for (core::RecordEvent& ev : events) {
    if (ev.kind == RecordEventKind::kAccepted) {
      try {
        file_->append(ev);
      } catch (const std::exception& e) {
        // The sample is not on disk; stop rather than go on prompting for samples that would
        // be lost too. A restart resumes with this one.
        ROS_FATAL("recorder: %s; stopping (the file keeps every sample accepted before)", e.what());
        failed_ = true;
        exit_code_ = 1;
        ros::shutdown();
        return;
      }
    }
    switch (ev.kind) {
      case RecordEventKind::kRefused:
      case RecordEventKind::kCancelled:
        ROS_WARN("recorder: %s", ev.text.c_str());
        break;
      case RecordEventKind::kPrompt:
        ROS_INFO("recorder: >>> %s", ev.text.c_str());
        break;
      default:
        ROS_INFO("recorder: %s", ev.text.c_str());
        break;
    }
    std_msgs::String status;
    status.data = std::string(core::recordEventKindName(ev.kind)) + ": " + ev.text;
    status_pub_.publish(status);
    if (ev.kind == RecordEventKind::kFinished) {
      std_msgs::Bool done;
      done.data = true;
      done_pub_.publish(done);
      if (exit_when_done_) ros::shutdown();
    }
  }
}

}  // namespace sign_hand
