#include "recorder_node.h"

#include <ctime>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include "sign_hand/record/gesture_capture.h"
#include "sign_hand/record/posture_session.h"
#include "sign_hand/ros/frame_conversion.h"

namespace sign_hand {
namespace {

using core::RecordEventKind;

// A list parameter: a YAML list of strings, or one space-separated string ("0 1 2", which
// keeps YAML from reading digits as numbers).
std::vector<std::string> listParam(ros::NodeHandle& pnh, const std::string& name,
                                   const std::vector<std::string>& fallback) {
  std::vector<std::string> list;
  if (pnh.getParam(name, list)) return list;
  std::string text;
  if (pnh.getParam(name, text)) {
    std::istringstream in(text);
    for (std::string w; in >> w;) list.push_back(w);
    return list;
  }
  if (pnh.hasParam(name))
    throw std::invalid_argument("~" + name + ": expected a list of strings or a space-separated string");
  return fallback;
}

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
  mode_ = pnh.param<std::string>("mode", "static");
  if (mode_ != "static" && mode_ != "dynamic")
    throw std::invalid_argument("~mode: expected static or dynamic, got '" + mode_ + "'");
  const std::string subject = pnh.param<std::string>("subject", "");
  const std::string path = pnh.param<std::string>("file", "");
  if (path.empty()) throw std::invalid_argument("~file: the frame file to append to is not set");
  exit_when_done_ = pnh.param("exit_when_done", true);
  core::ValidationOptions validation;
  validation.reject_multiple_hands = pnh.param("reject_multiple_hands", false);

  if (mode_ == "static") {
    core::PostureSessionConfig c;
    c.subject = subject;
    c.labels = listParam(pnh, "labels", {});
    c.positions = listParam(pnh, "positions", core::thesisPositions());
    c.frames_per_position = pnh.param("frames_per_position", c.frames_per_position);
    c.operator_start = pnh.param("operator_start", c.operator_start);
    c.prepare_s = pnh.param("prepare_time", c.prepare_s);
    c.max_unusable_fraction = pnh.param("max_unusable_fraction", c.max_unusable_fraction);
    c.max_speed = pnh.param("static_max_speed", c.max_speed);
    c.progress_every = pnh.param("progress_every", c.progress_every);
    c.validation = validation;
    core::checkPostureSessionConfig(c);  // before touching the file
    file_ = std::make_unique<core::RecordingFile>(
        path, subject,
        std::vector<std::string>{"recorded by sign_hand recorder (static postures, thesis 4.1), started " + utcNow(),
                                 "raw Leap frames, SI units, columns in datasets/README.md; one #@block per accepted "
                                 "(label, position)"});
    session_ = std::make_unique<core::PostureSession>(c, file_->counts());
  } else {
    core::GestureCaptureConfig c;
    c.subject = subject;
    c.gestures = listParam(pnh, "gestures", {});
    c.samples_per_gesture = pnh.param("samples_per_gesture", c.samples_per_gesture);
    c.frames_per_sample = pnh.param("frames_per_sample", c.frames_per_sample);
    c.frame_interval_s = pnh.param("frame_interval", c.frame_interval_s);
    c.max_invalid_fraction = pnh.param("max_invalid_fraction", c.max_invalid_fraction);
    c.preprocess.max_interior_invalid_run = pnh.param("max_interior_invalid_run", c.preprocess.max_interior_invalid_run);
    c.preprocess.trim.max_trim_fraction = pnh.param("max_trim_fraction", c.preprocess.trim.max_trim_fraction);
    c.preprocess.trim.motion_threshold = pnh.param("trim_motion_threshold", c.preprocess.trim.motion_threshold);
    c.preprocess.min_length = pnh.param("min_length", c.preprocess.min_length);
    c.preprocess.check_hand_up = pnh.param("check_hand_up", c.preprocess.check_hand_up);
    c.progress_every = pnh.param("gesture_progress_every", c.progress_every);
    c.validation = validation;
    core::checkGestureCaptureConfig(c);
    file_ = std::make_unique<core::RecordingFile>(
        path, subject,
        std::vector<std::string>{"recorded by sign_hand recorder (dynamic gestures, thesis 5.1), started " + utcNow(),
                                 "raw Leap frames, SI units, columns in datasets/README.md; one #@block per accepted "
                                 "sample"});
    session_ = std::make_unique<core::GestureCapture>(c, file_->counts());
  }

  if (!file_->recovery().message.empty()) ROS_WARN("recorder: %s", file_->recovery().message.c_str());
  for (const std::string& e : file_->readErrors()) ROS_WARN("recorder: reading the file: %s", e.c_str());
  ROS_INFO("recorder: %s mode, subject '%s', file %s (%zu readable frames already in it)", mode_.c_str(),
           subject.c_str(), path.c_str(), file_->framesInFile());

  status_pub_ = pnh.advertise<std_msgs::String>("status", 50, /*latch=*/true);
  done_pub_ = pnh.advertise<std_msgs::Bool>("done", 1, /*latch=*/true);
  std_msgs::Bool done;
  done.data = false;
  done_pub_.publish(done);
  start_sub_ = pnh.subscribe("start", 10, &RecorderNode::onStart, this);
  stop_sub_ = pnh.subscribe("stop", 10, &RecorderNode::onStop, this);
  const std::string topic = mode_ == "static" ? "hand_data_static" : "hand_data_dynamic";
  frames_sub_ = nh.subscribe(topic, pnh.param("queue_size", 1000), &RecorderNode::onFrame, this,
                             ros::TransportHints().tcpNoDelay());
  handle(session_->begin());
}

RecorderNode::~RecorderNode() {
  if (file_)
    ROS_INFO("recorder: stopped; this session appended %zu samples (%zu frames) to %s, %zu refused; the file "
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
      case RecordEventKind::kCancelled: ROS_WARN("recorder: %s", ev.text.c_str()); break;
      case RecordEventKind::kPrompt: ROS_INFO("recorder: >>> %s", ev.text.c_str()); break;
      default: ROS_INFO("recorder: %s", ev.text.c_str()); break;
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
