#include "leap_motion_node.h"

#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <stdexcept>
#include <vector>

#include "sign_hand/GroundTruth.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/ros/param_reader.h"
#include "source_factory.h"

namespace sign_hand {

LeapMotionNode::LeapMotionNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : pnh_(pnh) {
  LeapMotionNodeConfig config;
  core::ParamTable table = config.params();
  readParamsOrThrow(pnh, table, "leap_motion");
  frame_id_ = config.frame_id;
  rate_ = config.rate;
  loop_ = config.loop;
  publish_dynamic_ = config.publish_dynamic;
  start_delay_ = config.start_delay;
  wait_for_subscribers_ = config.wait_for_subscribers;
  wait_timeout_ = config.wait_timeout;
  const int queue = config.queue_size;

  source_ = makeFrameSource(config);
  ROS_INFO("leap_motion: source is %s", source_->describe().c_str());
  if (source_->needsPacing()) clock_ = std::make_unique<core::ReplayClock>(rate_);

  static_pub_ = nh.advertise<sign_hand::HandFrame>("hand_data_static", queue);
  if (publish_dynamic_)
    dynamic_pub_ = nh.advertise<sign_hand::HandFrame>("hand_data_dynamic", queue);
  truth_pub_ = nh.advertise<sign_hand::GroundTruth>("ground_truth", 50);
  done_pub_ = pnh.advertise<std_msgs::Bool>("replay_done", 1, /*latch=*/true);
  // A live device's state (no_service / no_device / tracking), latched; sources without one
  // (recordings, simulator) never publish it.
  status_pub_ = pnh.advertise<std_msgs::String>("status", 10, /*latch=*/true);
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
  if (wait_for_subscribers_ <= 0) return true;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wait_timeout_);
  while (ros::ok() && static_cast<int>(static_pub_.getNumSubscribers()) < wait_for_subscribers_) {
    if (ros::WallTime::now() > deadline) {
      ROS_WARN("leap_motion: only %u of %d subscribers after %.1f s; starting anyway",
               static_pub_.getNumSubscribers(), wait_for_subscribers_, wait_timeout_);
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
    if (rate_ > 0.0) {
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
  toMsg(f, frame_id_, *msg);
  static_pub_.publish(msg);
  if (publish_dynamic_) dynamic_pub_.publish(msg);
  ++published_;
  if (!f.valid) ++invalid_;
}

void LeapMotionNode::finishRecording() {
  ROS_INFO("leap_motion: end of recording after %lu frames (%lu invalid)",
           static_cast<unsigned long>(published_), static_cast<unsigned long>(invalid_));
  std_msgs::Bool done;
  done.data = true;
  done_pub_.publish(done);
}

int LeapMotionNode::run() {
  if (!waitForSubscribers()) return 0;
  if (start_delay_ > 0.0) ros::WallDuration(start_delay_).sleep();
  bool announced_end = false;
  while (ros::ok()) {
    std::optional<SourceEvent> ev = source_->next(0.05);
    publishStatus();
    if (ev) {
      publish(*ev);
    } else if (source_->finished()) {
      if (loop_ && source_->rewind()) continue;
      if (!announced_end) finishRecording();
      announced_end = true;
      ros::WallDuration(0.1).sleep();  // stay up (latched "done") until shut down
    }
    ros::spinOnce();
    ROS_INFO_THROTTLE(
        30.0, "leap_motion: %lu frames published (%lu invalid)%s",
        static_cast<unsigned long>(published_), static_cast<unsigned long>(invalid_),
        status_.empty()
            ? ""
            : ("; device " + status_ + ", lost " + std::to_string(losses_) + " times").c_str());
  }
  return 0;
}

}  // namespace sign_hand
