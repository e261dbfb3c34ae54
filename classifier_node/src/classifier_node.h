// classifier_node: the recognition stage of thesis Fig. 3.6.
//   /hand_data_static  -> StaticPostureRecogniser (SVM)  -> postures
//   /hand_data_dynamic -> GestureSpotter (ND-DTW)         -> gestures   (when ~gesture_model_path
//   is set)
// Both paths feed RecognitionArbiter, which lets a posture out once the hand has held still for
// a short hold, unless the motion before it shows a gesture, and the results go out as
// sign_hand/Prediction on /position_hand and /position_wrist (kind STATIC or DYNAMIC). Parameters:
// config/classifier.yaml. Topic names are relative (the node's namespace). Beside the topics:
// /diagnostics "classifier: recognition" (model, rates, rejections, drops), live tuning of the
// rejection, gate, hold and debounce through dynamic_reconfigure (cfg/Classifier.cfg), applied
// before the next frame; logger ros.sign_hand.classifier.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include "sign_hand/ClassifierConfig.h"
#include "sign_hand/HandFrame.h"
#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/pipeline/recognition_arbiter.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/pipeline/stream_silence.h"
#include "sign_hand/ros/classifier_params.h"
#include "sign_hand/source/frame_gaps.h"

namespace sign_hand {

class ClassifierNode {
 public:
  // Throws std::invalid_argument naming every bad parameter (before loading any model).
  ClassifierNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~ClassifierNode();

 private:
  // Loads (or re-loads) the models; on failure the node stays up, drops frames (counted) and
  // retries every ~model_retry_period, so fixing the file on disk is enough.
  bool loadModel();
  bool loadGestureModel();
  void onFrame(const sign_hand::HandFrame::ConstPtr& msg);
  void onDynamicFrame(const sign_hand::HandFrame::ConstPtr& msg);
  void publishPosture(const core::RecognisedPosture& posture);
  void publishGesture(const core::SpottedGesture& gesture);
  void releasePostures();
  // The recording has been played: report what still waits (a pending gesture, held postures).
  void onSourceDone(const std_msgs::Bool::ConstPtr& done);
  // No frame for ~silence_timeout: the stream stopped; report what waits, as at its end.
  void onSilenceTimer(const ros::WallTimerEvent&);
  void flushWaiting();
  void onStatusTimer(const ros::WallTimerEvent&);
  std::string statusLine() const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  // dynamic_reconfigure: keeps the change; applyReconfigure() makes it effective between frames.
  void onReconfigure(ClassifierConfig& config, std::uint32_t level);
  void applyReconfigure();

  // The parameters, read and checked once; the node reads them here (reconfigure changes them
  // here too, and the recogniser, spotter and arbiter are rebuilt from them).
  ClassifierNodeConfig config_;
  std::unique_ptr<core::StaticPostureRecogniser> recogniser_;
  core::HandFrame frame_;  // reused: the callback does not allocate per frame

  // Dynamic path (off when config_.gesture_model_path is empty).
  std::unique_ptr<core::GestureSpotter> spotter_;
  core::HandFrame dynamic_frame_;
  std::unique_ptr<core::RecognitionArbiter> arbiter_;
  std::string frame_id_;  // header.frame_id of the frames (for released postures)

  ros::Subscriber frames_sub_;
  ros::Subscriber dynamic_sub_;
  ros::Subscriber done_sub_;
  ros::Publisher hand_pub_;
  ros::Publisher wrist_pub_;
  ros::WallTimer status_timer_;
  ros::WallTimer retry_timer_;
  ros::WallTimer silence_timer_;
  core::StreamSilence silence_{0.0};
  diagnostic_updater::Updater updater_;
  ros::WallTimer diagnostics_timer_;
  ros::WallTime diag_time_;
  std::uint64_t diag_frames_ = 0;  // frames at the last diagnostics update
  std::unique_ptr<dynamic_reconfigure::Server<ClassifierConfig>> reconfigure_;
  std::optional<ClassifierConfig> pending_;  // a change not applied yet
  std::uint64_t reconfigures_ = 0;
  std::uint64_t dropped_without_model_ = 0;
  std::uint64_t dynamic_dropped_without_model_ = 0;
  // Frames that never reached a callback (subscription queue overflow in a flood, or lost
  // upstream), from frame-id gaps on each topic.
  core::FrameGapCounter static_gaps_;
  core::FrameGapCounter dynamic_gaps_;
  void countGaps(core::FrameGapCounter& gaps, std::int64_t frame_id, const char* topic);
  // Gestures on: one StreamOrder judges each frame once for both paths. A frame arrives on both
  // topics; the first callback to see it judges it, the other finds the verdict here (a frame
  // seen twice on one topic is judged again: a duplicate).
  enum Path : std::uint8_t { kStaticPath = 1, kDynamicPath = 2 };
  core::StreamVerdict streamOrder(const core::HandFrame& frame, Path path);
  struct Verdict {
    std::int64_t frame_id;
    double stamp;
    core::StreamVerdict verdict;
    std::uint8_t paths;  // which callbacks have used it
  };
  core::StreamOrder order_;
  std::deque<Verdict> verdicts_;  // the newest frames' verdicts
};

}  // namespace sign_hand
