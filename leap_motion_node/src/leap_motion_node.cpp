#include "leap_motion_node.h"

#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/ros/param_reader.h"
#include "source_factory.h"

namespace sign_hand {

LeapMotionNode::LeapMotionNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : pnh_(pnh), updater_(nh, pnh) {
  core::ParamTable table = config_.params();
  readParamsOrThrow(pnh, table, "leap_motion");
  const int queue = config_.queue_size;

  source_ = makeFrameSource(config_);
  ROS_INFO_NAMED("leap", "leap_motion: source is %s", source_->describe().c_str());
  if (source_->needsPacing()) clock_ = std::make_unique<core::ReplayClock>(config_.rate);

  static_pub_ = nh.advertise<sign_hand::HandFrame>("hand_data_static", queue);
  if (config_.publish_dynamic)
    dynamic_pub_ = nh.advertise<sign_hand::HandFrame>("hand_data_dynamic", queue);
  truth_pub_ = nh.advertise<sign_hand::GroundTruth>("ground_truth", 50);
  done_pub_ = pnh.advertise<std_msgs::Bool>("replay_done", 1, /*latch=*/true);
  // A live device's state (no_service / no_device / tracking), latched; sources without one
  // (recordings, simulator) never publish it.
  status_pub_ = pnh.advertise<std_msgs::String>("status", 10, /*latch=*/true);

  updater_.setHardwareID(source_->describe());
  diag_time_ = ros::WallTime::now();
  updater_.add("frames", this, &LeapMotionNode::diagnose);
}

// From the counters the node keeps, per diagnostics period (wall time: a paused replay is not
// a fast one).
void LeapMotionNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  using diagnostic_msgs::DiagnosticStatus;
  const ros::WallTime now = ros::WallTime::now();
  const double dt = std::max(1e-3, (now - diag_time_).toSec());
  const std::uint64_t frames = published_ - diag_published_;
  const std::uint64_t invalid = invalid_ - diag_invalid_;
  const double rate = static_cast<double>(frames) / dt;
  const double invalid_share = frames ? static_cast<double>(invalid) / frames : 0.0;
  diag_time_ = now;
  diag_published_ = published_;
  diag_invalid_ = invalid_;
  const std::string device = status_.empty() ? "n/a (" + source_->describe() + ")" : status_;
  if (status_ == "no_service" || status_ == "no_device")
    stat.summaryf(DiagnosticStatus::ERROR, "no device (%s)", status_.c_str());
  else if (finished_)
    stat.summary(DiagnosticStatus::OK, "recording played to its end");
  else if (frames == 0)
    stat.summary(DiagnosticStatus::WARN, "no frames");
  else if (invalid_share > config_.max_invalid_fraction)
    stat.summaryf(DiagnosticStatus::WARN, "%.0f %% of the frames invalid (no hand, tracking lost)",
                  100.0 * invalid_share);
  else
    stat.summaryf(DiagnosticStatus::OK, "%.1f frames/s", rate);
  stat.add("device", device);
  stat.add("device attached", status_.empty()         ? std::string("n/a")
                              : status_ == "tracking" ? "yes"
                                                      : "no");
  stat.add("frame rate (frames/s)", rate);
  stat.add("invalid fraction", invalid_share);
  stat.add("frames published", published_);
  stat.add("invalid frames", invalid_);
  stat.add("tracking losses", losses_);
  stat.add("frame_id", config_.frame_id);
}

void LeapMotionNode::publishStatus() {
  const std::string status = source_->status();
  if (status.empty() || status == status_) return;
  if (status_ == "tracking") ++losses_;
  status_ = status;
  std_msgs::String msg;
  msg.data = status;
  status_pub_.publish(msg);
}

bool LeapMotionNode::waitForSubscribers() {
  if (config_.wait_for_subscribers <= 0) return true;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.wait_timeout);
  while (ros::ok() &&
         static_cast<int>(static_pub_.getNumSubscribers()) < config_.wait_for_subscribers) {
    if (ros::WallTime::now() > deadline) {
      ROS_WARN_NAMED("leap", "leap_motion: only %u of %d subscribers after %.1f s; starting anyway",
                     static_pub_.getNumSubscribers(), config_.wait_for_subscribers,
                     config_.wait_timeout);
      return true;
    }
    ros::WallDuration(0.05).sleep();
  }
  return ros::ok();
}

void LeapMotionNode::publish(SourceEvent& ev) {
  core::HandFrame& f = ev.frame;
  const std::int64_t source_id = f.frame_id;
  if (clock_) {
    const double due = clock_->due(f.stamp, ros::Time::now().toSec());
    const ros::Time due_time(due);
    if (config_.rate > 0.0) {
      const ros::Duration wait = due_time - ros::Time::now();
      if (wait > ros::Duration(0)) wait.sleep();
    }
    f.stamp = due;
    f.frame_id = clock_->mapId(source_id);
  }  // else a live device: the source stamped the frame with its tracking time in ROS time
  if (ev.truth) {
    const std::int64_t shift = f.frame_id - source_id;
    ev.truth->first_frame_id += shift;
    ev.truth->last_frame_id += shift;
    ev.truth->header.stamp = ros::Time(f.stamp);
    truth_pub_.publish(*ev.truth);
  }
  auto msg = boost::make_shared<sign_hand::HandFrame>();
  toMsg(f, config_.frame_id, *msg);
  static_pub_.publish(msg);
  if (config_.publish_dynamic) dynamic_pub_.publish(msg);
  ++published_;
  if (!f.valid) ++invalid_;
}

void LeapMotionNode::finishRecording() {
  ROS_INFO_NAMED("leap", "leap_motion: end of recording after %lu frames (%lu invalid)",
                 static_cast<unsigned long>(published_), static_cast<unsigned long>(invalid_));
  std_msgs::Bool done;
  done.data = true;
  done_pub_.publish(done);
}

int LeapMotionNode::run() {
  if (!waitForSubscribers()) return 0;
  if (config_.start_delay > 0.0) ros::WallDuration(config_.start_delay).sleep();
  bool announced_end = false;
  while (ros::ok()) {
    std::optional<SourceEvent> ev = source_->next(0.05);
    publishStatus();
    if (ev) {
      publish(*ev);
    } else if (source_->finished()) {
      if (config_.loop && source_->rewind()) continue;
      if (!announced_end) finishRecording();
      announced_end = finished_ = true;
      ros::WallDuration(0.1).sleep();  // stay up (latched "done") until shut down
    }
    ros::spinOnce();
    updater_.update();  // rate-limited to ~diagnostic_period
    ROS_INFO_THROTTLE_NAMED(
        30.0, "leap", "leap_motion: %lu frames published (%lu invalid)%s",
        static_cast<unsigned long>(published_), static_cast<unsigned long>(invalid_),
        status_.empty()
            ? ""
            : ("; device " + status_ + ", lost " + std::to_string(losses_) + " times").c_str());
  }
  return 0;
}

}  // namespace sign_hand
