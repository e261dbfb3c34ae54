// leap_motion_node: frames from a FrameSource onto hand_data_static (and, for the dynamic
// path, hand_data_dynamic), plus ground_truth when the source knows it (relative names: the
// node's namespace). /diagnostics "leap_motion: frames": device, frame rate, invalid share.
// Logger ros.sign_hand.leap.
#pragma once

#include <memory>
#include <string>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include "frame_source.h"
#include "sign_hand/ros/leap_motion_params.h"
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
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle& pnh_;
  std::unique_ptr<FrameSource> source_;
  ros::Publisher static_pub_;
  ros::Publisher dynamic_pub_;
  ros::Publisher truth_pub_;
  ros::Publisher done_pub_;
  ros::Publisher status_pub_;

  LeapMotionNodeConfig config_;  // the parameters, read and checked once (the node reads them here)
  std::unique_ptr<core::ReplayClock> clock_;

  std::uint64_t published_ = 0;
  std::uint64_t invalid_ = 0;
  std::string status_;        // last published ~status ("" until the source reports one)
  std::uint64_t losses_ = 0;  // times the device went from tracking to lost
  bool finished_ = false;     // the recording has been played

  diagnostic_updater::Updater updater_;
  std::uint64_t diag_published_ = 0;  // published_ and invalid_ at the last update
  std::uint64_t diag_invalid_ = 0;
  ros::WallTime diag_time_;
};

}  // namespace sign_hand
