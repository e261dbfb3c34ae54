// classifier_node: /hand_data_static frames -> StaticPostureRecogniser -> one
// sign_hand/Prediction per recognised (or held-but-rejected) posture on /position_hand and
// /position_wrist. Parameters: config/classifier.yaml.
#pragma once

#include <memory>
#include <string>

#include <ros/ros.h>

#include "sign_hand/HandFrame.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"

namespace sign_hand {

class ClassifierNode {
 public:
  ClassifierNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~ClassifierNode();

 private:
  // Loads (or re-loads) the model; on failure the node stays up, drops frames (counted) and
  // retries every ~model_retry_period, so fixing the file on disk is enough.
  bool loadModel();
  void onFrame(const sign_hand::HandFrame::ConstPtr& msg);
  void onStatusTimer(const ros::WallTimerEvent&);
  std::string statusLine() const;

  std::string model_path_;
  core::StaticRecogniserOptions options_;
  double rejection_threshold_ = -1.0;  // < 0: the model's own
  std::unique_ptr<core::StaticPostureRecogniser> recogniser_;
  core::HandFrame frame_;  // reused: the callback does not allocate per frame

  ros::Subscriber frames_sub_;
  ros::Publisher hand_pub_;
  ros::Publisher wrist_pub_;
  ros::WallTimer status_timer_;
  ros::WallTimer retry_timer_;
  std::uint64_t dropped_without_model_ = 0;
  bool verbose_ = true;
};

}  // namespace sign_hand
