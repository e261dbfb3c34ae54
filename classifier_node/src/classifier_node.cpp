#include "classifier_node.h"

#include "sign_hand/Prediction.h"
#include "sign_hand/ros/frame_conversion.h"

namespace sign_hand {

ClassifierNode::ClassifierNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  model_path_ = pnh.param<std::string>("model_path", "");
  options_.gate.max_speed = pnh.param("static_max_speed", 0.010);
  options_.average_window = pnh.param("average_window", 6);
  options_.debounce.window_frames = pnh.param("debounce_window", 12);
  options_.debounce.min_fraction = pnh.param("debounce_min_fraction", 0.75);
  options_.debounce.rearm_after_s = pnh.param("rearm_after", 0.2);
  options_.debounce.rearm_after_absence_s = pnh.param("rearm_after_absence", 0.5);
  options_.rearm_speed = pnh.param("rearm_speed", 0.05);
  options_.rearm_moving_parts = pnh.param("rearm_moving_parts", 2);
  options_.validation.reject_multiple_hands = pnh.param("reject_multiple_hands", false);
  rejection_threshold_ = pnh.param("rejection_threshold", -1.0);
  verbose_ = pnh.param("verbose", true);

  hand_pub_ = nh.advertise<sign_hand::Prediction>("position_hand", 20);
  wrist_pub_ = nh.advertise<sign_hand::Prediction>("position_wrist", 20);
  if (!loadModel()) {
    retry_timer_ = nh.createWallTimer(ros::WallDuration(pnh.param("model_retry_period", 5.0)),
                                      [this](const ros::WallTimerEvent&) {
                                        if (loadModel()) retry_timer_.stop();
                                      });
  }
  // A deep queue: a burst of frames (replay at full speed) must not be dropped silently.
  frames_sub_ = nh.subscribe("hand_data_static", pnh.param("queue_size", 500), &ClassifierNode::onFrame, this,
                             ros::TransportHints().tcpNoDelay());
  status_timer_ = nh.createWallTimer(ros::WallDuration(pnh.param("status_period", 30.0)), &ClassifierNode::onStatusTimer, this);
}

ClassifierNode::~ClassifierNode() {
  ROS_INFO("classifier: final counts: %s", statusLine().c_str());
}

bool ClassifierNode::loadModel() {
  if (model_path_.empty()) {
    ROS_ERROR("classifier: ~model_path is not set; frames are dropped until it is");
    return false;
  }
  try {
    auto classifier = core::loadPostureClassifier(model_path_);
    if (rejection_threshold_ >= 0.0) classifier->setRejectionThreshold(rejection_threshold_);
    recogniser_ = std::make_unique<core::StaticPostureRecogniser>(std::move(classifier), options_);
  } catch (const std::exception& e) {
    ROS_ERROR("classifier: cannot use model: %s (frames are dropped; retrying)", e.what());
    return false;
  }
  const auto& c = recogniser_->classifier();
  std::string classes;
  for (const auto& n : c.classNames()) classes += (classes.empty() ? "" : " ") + n;
  ROS_INFO("classifier: model %s (%s, feature %s/%d, %d classes: %s; reject below %.2f)", model_path_.c_str(),
           c.type().c_str(), c.featureName().c_str(), c.featureDimension(), c.classCount(), classes.c_str(),
           c.rejectionThreshold());
  return true;
}

void ClassifierNode::onFrame(const sign_hand::HandFrame::ConstPtr& msg) {
  if (!recogniser_) {
    ++dropped_without_model_;
    ROS_ERROR_THROTTLE(10.0, "classifier: no usable model; %lu frames dropped so far",
                       static_cast<unsigned long>(dropped_without_model_));
    return;
  }
  fromMsg(*msg, frame_);
  const std::uint64_t defects_before = recogniser_->counters().defects.total();
  std::optional<core::RecognisedPosture> posture = recogniser_->process(frame_);
  if (recogniser_->counters().defects.total() != defects_before)
    ROS_WARN_THROTTLE(5.0, "classifier: dropping unusable frames (%s)", recogniser_->counters().defects.summary().c_str());
  if (!posture) return;

  sign_hand::Prediction out;
  out.header.stamp = msg->header.stamp;
  out.header.frame_id = msg->header.frame_id;
  out.source_frame_id = posture->frame_id;
  out.label = posture->label;
  out.confidence = static_cast<float>(posture->confidence);
  out.kind = sign_hand::Prediction::KIND_STATIC;
  out.rejected = posture->rejected;
  hand_pub_.publish(out);
  wrist_pub_.publish(out);
  if (verbose_) {
    if (posture->rejected) ROS_INFO("classifier: held posture rejected (confidence %.2f)", posture->confidence);
    else ROS_INFO("classifier: posture %s (confidence %.2f)", posture->label.c_str(), posture->confidence);
  }
}

std::string ClassifierNode::statusLine() const {
  if (!recogniser_) return "no model, " + std::to_string(dropped_without_model_) + " frames dropped";
  const auto& c = recogniser_->counters();
  char buf[256];
  std::snprintf(buf, sizeof buf, "frames %lu, moving %lu, classified %lu (%lu below threshold), postures %lu, rejected %lu; dropped: %s",
                static_cast<unsigned long>(c.frames), static_cast<unsigned long>(c.moving),
                static_cast<unsigned long>(c.classified), static_cast<unsigned long>(c.rejected_answers),
                static_cast<unsigned long>(c.events), static_cast<unsigned long>(c.rejected_events),
                c.defects.summary().c_str());
  return buf;
}

void ClassifierNode::onStatusTimer(const ros::WallTimerEvent&) { ROS_INFO("classifier: %s", statusLine().c_str()); }

}  // namespace sign_hand
