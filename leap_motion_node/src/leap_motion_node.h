// leap_motion_node: frames from a FrameSource onto /hand_data_static (and, for the dynamic
// path, /hand_data_dynamic), plus /ground_truth when the source knows it.
#pragma once

#include <memory>
#include <string>

#include <ros/ros.h>

#include "frame_source.h"
#include "sign_hand/source/replay_clock.h"

namespace sign_hand {

class LeapMotionNode {
 public:
  LeapMotionNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Runs until shutdown; returns the process exit code.
  int run();

 private:
  bool waitForSubscribers();
  void publish(SourceEvent& event);
  void finishRecording();
  void publishStatus();

  ros::NodeHandle& pnh_;
  std::unique_ptr<FrameSource> source_;
  ros::Publisher static_pub_;
  ros::Publisher dynamic_pub_;
  ros::Publisher truth_pub_;
  ros::Publisher done_pub_;
  ros::Publisher status_pub_;

  std::string frame_id_;
  double rate_ = 1.0;
  bool loop_ = false;
  bool publish_dynamic_ = false;
  double start_delay_ = 0.0;
  int wait_for_subscribers_ = 0;
  double wait_timeout_ = 10.0;
  std::unique_ptr<core::ReplayClock> clock_;

  std::uint64_t published_ = 0;
  std::uint64_t invalid_ = 0;
  std::string status_;        // last published ~status ("" until the source reports one)
  std::uint64_t losses_ = 0;  // times the device went from tracking to lost
};

}  // namespace sign_hand
