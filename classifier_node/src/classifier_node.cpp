#include "classifier_node.h"

#include <stdexcept>
#include <vector>

#include "sign_hand/Prediction.h"
#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/ros/param_reader.h"

#include <algorithm>
#include <cmath>

namespace sign_hand {

ClassifierNode::ClassifierNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : updater_(nh, pnh) {
  // Every option is read and checked before any model is loaded: a bad value stops the node
  // once, by name, instead of surfacing as an unusable model retried forever.
  core::ParamTable table = config_.params();
  readParamsOrThrow(pnh, table, "classifier");
  config_.deriveShared();
  order_ = core::StreamOrder(config_.recogniser.order);

  hand_pub_ = nh.advertise<sign_hand::Prediction>("position_hand", 20);
  wrist_pub_ = nh.advertise<sign_hand::Prediction>("position_wrist", 20);
  const bool ok = loadModel();
  const bool gesture_ok = loadGestureModel();
  if (!ok || !gesture_ok) {
    retry_timer_ = nh.createWallTimer(
        ros::WallDuration(config_.model_retry_period), [this](const ros::WallTimerEvent&) {
          const bool s = recogniser_ || loadModel();
          const bool g = config_.gesture_model_path.empty() || spotter_ || loadGestureModel();
          if (s && g) retry_timer_.stop();
        });
  }
  // Deep queues: a burst of frames (replay at full speed) must not be dropped silently. The
  // dynamic subscription comes first, so a recording that waits for its static subscriber
  // finds the dynamic one connected too.
  const int queue = config_.queue_size;
  if (!config_.gesture_model_path.empty())
    dynamic_sub_ = nh.subscribe("hand_data_dynamic", queue, &ClassifierNode::onDynamicFrame, this,
                                ros::TransportHints().tcpNoDelay());
  frames_sub_ = nh.subscribe("hand_data_static", queue, &ClassifierNode::onFrame, this,
                             ros::TransportHints().tcpNoDelay());
  if (!config_.gesture_model_path.empty())
    done_sub_ = nh.subscribe(config_.source_done_topic, 1, &ClassifierNode::onSourceDone, this);
  status_timer_ = nh.createWallTimer(ros::WallDuration(config_.status_period),
                                     &ClassifierNode::onStatusTimer, this);
  if (!config_.gesture_model_path.empty() && config_.silence_timeout > 0.0) {
    // Checked four times per timeout: a stopped stream is flushed within 1.25 timeouts.
    silence_ = core::StreamSilence(config_.silence_timeout);
    silence_timer_ = nh.createWallTimer(ros::WallDuration(config_.silence_timeout / 4.0),
                                        &ClassifierNode::onSilenceTimer, this);
  }

  updater_.setHardwareID("none");
  diag_time_ = ros::WallTime::now();
  updater_.add("recognition", this, &ClassifierNode::diagnose);
  diagnostics_timer_ = nh.createWallTimer(
      ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) { updater_.update(); });
  // Starts from the ~parameters just read (the first callback changes nothing).
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ClassifierConfig>>(pnh);
  reconfigure_->setCallback(
      [this](ClassifierConfig& c, std::uint32_t level) { onReconfigure(c, level); });
}

void ClassifierNode::onReconfigure(ClassifierConfig& c, std::uint32_t) {
  const bool same = c.rejection_threshold == config_.rejection_threshold &&
                    c.static_max_speed == config_.recogniser.gate.max_speed &&
                    c.posture_hold == config_.arbiter.hold_s &&
                    c.debounce_window == config_.recogniser.debounce.window_frames &&
                    c.debounce_min_fraction == config_.recogniser.debounce.min_fraction &&
                    c.gesture_rejection_gamma == config_.gesture_rejection_gamma;
  if (!same) pending_ = c;  // the frame callbacks run on this thread too: no lock needed
}

// Between two frames: the new values go into the parameter table's config, the shared values
// are derived again, and the recogniser, spotter and arbiter are rebuilt from them (what they
// held, a half-debounced posture or a pending gesture, starts over).
void ClassifierNode::applyReconfigure() {
  if (!pending_) return;
  const ClassifierConfig c = *pending_;
  pending_.reset();
  config_.rejection_threshold = c.rejection_threshold;
  config_.recogniser.gate.max_speed = c.static_max_speed;
  config_.arbiter.hold_s = c.posture_hold;
  config_.recogniser.debounce.window_frames = c.debounce_window;
  config_.recogniser.debounce.min_fraction = c.debounce_min_fraction;
  config_.gesture_rejection_gamma = c.gesture_rejection_gamma;
  config_.deriveShared();
  ++reconfigures_;
  ROS_INFO_NAMED("classifier",
                 "classifier: reconfigured: rejection_threshold %.3f, static_max_speed %.4f m/s, "
                 "posture_hold %.3f s, debounce %d frames / %.2f, gesture_rejection_gamma %.2f",
                 c.rejection_threshold, c.static_max_speed, c.posture_hold, c.debounce_window,
                 c.debounce_min_fraction, c.gesture_rejection_gamma);
  if (recogniser_) loadModel();
  if (spotter_) loadGestureModel();
}

void ClassifierNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  using diagnostic_msgs::DiagnosticStatus;
  const ros::WallTime now = ros::WallTime::now();
  const double dt = std::max(1e-3, (now - diag_time_).toSec());
  diag_time_ = now;
  const std::uint64_t frames = recogniser_ ? recogniser_->counters().frames : 0;
  const double rate = static_cast<double>(frames - std::min(frames, diag_frames_)) / dt;
  diag_frames_ = frames;
  stat.add("model", config_.model_path);
  stat.add("gesture model",
           config_.gesture_model_path.empty() ? "(none)" : config_.gesture_model_path);
  stat.add("frames dropped without a model", dropped_without_model_);
  stat.add("reconfigured", reconfigures_);
  if (!recogniser_) {
    stat.summaryf(DiagnosticStatus::ERROR, "no usable model (%s); frames are dropped",
                  config_.model_path.c_str());
    return;
  }
  if (!config_.gesture_model_path.empty() && !spotter_)
    stat.summaryf(DiagnosticStatus::ERROR, "no usable gesture model (%s)",
                  config_.gesture_model_path.c_str());
  else
    stat.summaryf(DiagnosticStatus::OK, "%s model, %.1f frames/s",
                  recogniser_->classifier().type().c_str(), rate);
  const auto& c = recogniser_->counters();
  stat.add("classifier", recogniser_->classifier().type());
  stat.add("classes", recogniser_->classifier().classCount());
  stat.add("rejection threshold", recogniser_->classifier().rejectionThreshold());
  stat.add("frame rate (frames/s)", rate);
  stat.add("frames", c.frames);
  stat.add("moving", c.moving);
  stat.add("classified", c.classified);
  stat.add("below threshold", c.rejected_answers);
  stat.add("postures", c.events);
  stat.add("postures rejected", c.rejected_events);
  stat.add("dropped", c.defects.total());
  stat.add("dropped by reason", c.defects.summary());
  stat.add("stream discontinuities", c.discontinuities);
  if (spotter_) {
    const auto& d = spotter_->counters();
    stat.add("gestures", d.gestures);
    stat.add("gesture windows rejected", d.windows_rejected);
    stat.add("dynamic frames dropped", d.defects.total());
  }
}

ClassifierNode::~ClassifierNode() {
  ROS_INFO_NAMED("classifier", "classifier: final counts: %s", statusLine().c_str());
}

bool ClassifierNode::loadModel() {
  if (config_.model_path.empty()) {
    ROS_ERROR_NAMED("classifier",
                    "classifier: ~model_path is not set; frames are dropped until it is");
    return false;
  }
  try {
    auto classifier = core::loadPostureClassifier(config_.model_path);
    if (config_.rejection_threshold >= 0.0)
      classifier->setRejectionThreshold(config_.rejection_threshold);
    recogniser_ =
        std::make_unique<core::StaticPostureRecogniser>(std::move(classifier), config_.recogniser);
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED("classifier", "classifier: cannot use model: %s (frames are dropped; retrying)",
                    e.what());
    return false;
  }
  const auto& c = recogniser_->classifier();
  std::string classes;
  for (const auto& n : c.classNames()) classes += (classes.empty() ? "" : " ") + n;
  ROS_INFO_NAMED("classifier",
                 "classifier: model %s (%s, feature %s/%d, %d classes: %s; reject below %.2f)",
                 config_.model_path.c_str(), c.type().c_str(), c.featureName().c_str(),
                 c.featureDimension(), c.classCount(), classes.c_str(), c.rejectionThreshold());
  return true;
}

bool ClassifierNode::loadGestureModel() {
  if (config_.gesture_model_path.empty()) {
    ROS_INFO_NAMED("classifier", "classifier: no ~gesture_model_path: static postures only");
    return true;
  }
  try {
    auto model = std::make_shared<core::DtwClassifier>(core::DtwClassifier::load(
        config_.gesture_model_path,
        core::ModelExpectation{core::kGestureFeatureName, core::kGestureFeatureDimension, {}, 0}));
    if (config_.gesture_rejection_gamma >= 0.0)
      model->setRejectionGamma(config_.gesture_rejection_gamma);
    spotter_ = std::make_unique<core::GestureSpotter>(model, config_.spotter);
    arbiter_ = std::make_unique<core::RecognitionArbiter>(config_.arbiter);
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED(
        "classifier",
        "classifier: cannot use gesture model: %s (dynamic frames are dropped; retrying)",
        e.what());
    return false;
  }
  const auto& m = spotter_->model();
  std::string classes;
  for (const auto& n : m.classNames()) classes += (classes.empty() ? "" : " ") + n;
  ROS_INFO_NAMED(
      "classifier",
      "classifier: gesture model %s (%s, %d templates, %d classes: %s); a posture counts after a "
      "%.2f s "
      "hold unless the motion before it was a gesture's",
      config_.gesture_model_path.c_str(), core::DtwClassifier::kType, m.templateCount(),
      m.classCount(), classes.c_str(), config_.arbiter.hold_s);
  return true;
}

void ClassifierNode::countGaps(core::FrameGapCounter& gaps, std::int64_t frame_id,
                               const char* topic) {
  const std::uint64_t before = gaps.missing();
  gaps.observe(frame_id);
  if (gaps.missing() != before)
    ROS_WARN_THROTTLE(5.0,
                      "classifier: %lu frames on %s never arrived (frame-id gaps: the "
                      "subscription queue of ~queue_size %d overflowed, or the source lost them)",
                      static_cast<unsigned long>(gaps.missing()), topic, config_.queue_size);
}

core::StreamVerdict ClassifierNode::streamOrder(const core::HandFrame& frame, Path path) {
  for (auto it = verdicts_.rbegin(); it != verdicts_.rend(); ++it)
    if (it->frame_id == frame.frame_id && it->stamp == frame.stamp && !(it->paths & path)) {
      it->paths |= path;
      return it->verdict;
    }
  const core::StreamVerdict verdict = order_.check(frame);
  verdicts_.push_back({frame.frame_id, frame.stamp, verdict, static_cast<std::uint8_t>(path)});
  // The two subscriptions' queues may drift apart by a burst; a verdict older than this many
  // frames is judged again (as a late frame).
  while (verdicts_.size() > static_cast<std::size_t>(config_.queue_size)) verdicts_.pop_front();
  return verdict;
}

void ClassifierNode::onFrame(const sign_hand::HandFrame::ConstPtr& msg) {
  applyReconfigure();
  countGaps(static_gaps_, msg->leap_frame_id, "hand_data_static");
  if (!recogniser_) {
    ++dropped_without_model_;
    ROS_ERROR_THROTTLE_NAMED(10.0, "classifier",
                             "classifier: no usable model; %lu frames dropped so far",
                             static_cast<unsigned long>(dropped_without_model_));
    return;
  }
  frame_id_ = msg->header.frame_id;
  fromMsg(*msg, frame_);
  const std::uint64_t defects_before = recogniser_->counters().defects.total();
  const std::uint64_t breaks_before = recogniser_->counters().discontinuities;
  std::optional<core::RecognisedPosture> posture =
      config_.gesture_model_path.empty()
          ? recogniser_->process(frame_)
          : recogniser_->process(frame_, streamOrder(frame_, kStaticPath));
  if (recogniser_->counters().defects.total() != defects_before)
    ROS_WARN_THROTTLE_NAMED(5.0, "classifier", "classifier: dropping unusable frames (%s)",
                            recogniser_->counters().defects.summary().c_str());
  if (recogniser_->counters().discontinuities != breaks_before)
    ROS_WARN_THROTTLE_NAMED(
        1.0, "classifier",
        "classifier: the frame stream jumped (frame %ld at %.3f s; clock step, restart or "
        "loop): filters reset, going on (%lu discontinuities so far)",
        static_cast<long>(frame_.frame_id), frame_.stamp,
        static_cast<unsigned long>(recogniser_->counters().discontinuities));
  if (arbiter_) {
    arbiter_->observe(frame_);
    if (posture) arbiter_->addPosture(*posture);
    releasePostures();
  } else if (posture) {
    publishPosture(*posture);
  }
}

void ClassifierNode::onDynamicFrame(const sign_hand::HandFrame::ConstPtr& msg) {
  applyReconfigure();
  countGaps(dynamic_gaps_, msg->leap_frame_id, "hand_data_dynamic");
  if (!spotter_) {
    ++dynamic_dropped_without_model_;
    return;
  }
  silence_.frameArrived(ros::WallTime::now().toSec());
  fromMsg(*msg, dynamic_frame_);
  const std::uint64_t breaks_before = spotter_->counters().discontinuities;
  std::optional<core::SpottedGesture> g =
      spotter_->process(dynamic_frame_, streamOrder(dynamic_frame_, kDynamicPath));
  if (spotter_->counters().discontinuities != breaks_before) {
    // Postures held for arbitration carry the old stream's stamps: release them now, or a
    // clock stepped back would hold them until it caught up.
    if (g)
      for (const auto& p : arbiter_->addGesture(*g)) publishPosture(p.posture);
    for (const auto& p : arbiter_->flush()) publishPosture(p.posture);
    if (g) publishGesture(*g);
    releasePostures();
    return;
  }
  if (g) {
    for (const auto& p : arbiter_->addGesture(*g)) publishPosture(p.posture);
    publishGesture(*g);
  }
  releasePostures();
}

void ClassifierNode::releasePostures() {
  for (const auto& p : arbiter_->release(spotter_->pending())) publishPosture(p.posture);
}

void ClassifierNode::onSourceDone(const std_msgs::Bool::ConstPtr& done) {
  if (!done->data || !spotter_) return;
  flushWaiting();
}

void ClassifierNode::onSilenceTimer(const ros::WallTimerEvent&) {
  if (!spotter_ || !silence_.becameSilent(ros::WallTime::now().toSec())) return;
  const std::size_t waiting = arbiter_->waiting();
  const bool pending = spotter_->pending().has_value();
  if (waiting == 0 && !pending) return;
  ROS_INFO(
      "classifier: no frame for %.2f s: the stream stopped; reporting what waits (%zu "
      "postures%s)",
      silence_.timeout(), waiting, pending ? ", a gesture candidate" : "");
  flushWaiting();
}

void ClassifierNode::flushWaiting() {
  if (std::optional<core::SpottedGesture> g = spotter_->flush()) {
    for (const auto& p : arbiter_->addGesture(*g)) publishPosture(p.posture);
    publishGesture(*g);
  }
  for (const auto& p : arbiter_->flush()) publishPosture(p.posture);
}

void ClassifierNode::publishPosture(const core::RecognisedPosture& posture) {
  sign_hand::Prediction out;
  out.header.stamp = ros::Time(posture.stamp);
  out.header.frame_id = frame_id_;
  out.source_frame_id = posture.frame_id;
  out.label = posture.label;
  out.confidence = static_cast<float>(posture.confidence);
  out.kind = sign_hand::Prediction::KIND_STATIC;
  out.rejected = posture.rejected;
  hand_pub_.publish(out);
  wrist_pub_.publish(out);
  if (config_.verbose) {
    if (posture.rejected)
      ROS_INFO_NAMED("classifier", "classifier: held posture rejected (confidence %.2f)",
                     posture.confidence);
    else
      ROS_INFO_NAMED("classifier", "classifier: posture %s (confidence %.2f)",
                     posture.label.c_str(), posture.confidence);
  }
}

void ClassifierNode::publishGesture(const core::SpottedGesture& g) {
  sign_hand::Prediction out;
  out.header.stamp = ros::Time(g.reported_stamp);
  out.header.frame_id = frame_id_;
  out.source_frame_id = g.reported_frame_id;
  out.first_frame_id = g.first_frame_id;
  out.last_frame_id = g.last_frame_id;
  out.label = g.label;
  out.confidence = static_cast<float>(g.confidence);
  out.kind = sign_hand::Prediction::KIND_DYNAMIC;
  out.rejected = false;
  hand_pub_.publish(out);
  wrist_pub_.publish(out);
  if (config_.verbose)
    ROS_INFO_NAMED(
        "classifier",
        "classifier: gesture %s (confidence %.2f, DTW distance %.3f of threshold %.3f, %.1f s)",
        g.label.c_str(), g.confidence, g.distance, g.threshold, g.last_stamp - g.first_stamp);
}

std::string ClassifierNode::statusLine() const {
  std::string lost = "; never arrived (frame-id gaps): " + std::to_string(static_gaps_.missing());
  if (!config_.gesture_model_path.empty())
    lost += " static, " + std::to_string(dynamic_gaps_.missing()) + " dynamic";
  if (!recogniser_)
    return "no model, " + std::to_string(dropped_without_model_) + " frames dropped" + lost;
  const auto& c = recogniser_->counters();
  char buf[512];
  int n = std::snprintf(
      buf, sizeof buf,
      "frames %lu, moving %lu, classified %lu (%lu below threshold), postures %lu, rejected %lu; "
      "dropped: %s; stream discontinuities %lu",
      static_cast<unsigned long>(c.frames), static_cast<unsigned long>(c.moving),
      static_cast<unsigned long>(c.classified), static_cast<unsigned long>(c.rejected_answers),
      static_cast<unsigned long>(c.events), static_cast<unsigned long>(c.rejected_events),
      c.defects.summary().c_str(), static_cast<unsigned long>(c.discontinuities));
  std::string line(buf, static_cast<std::size_t>(std::max(0, std::min<int>(n, sizeof buf - 1))));
  if (spotter_) {
    const auto& d = spotter_->counters();
    const auto& a = arbiter_->counters();
    std::snprintf(
        buf, sizeof buf,
        "; dynamic: frames %lu, windows %lu (still %lu, dropped %lu, classified %lu, rejected "
        "%lu), "
        "gestures %lu; postures dropped: transitional %lu, a gesture's handshape %lu, superseded "
        "by "
        "gestures %lu; dropped: %s",
        static_cast<unsigned long>(d.frames), static_cast<unsigned long>(d.windows),
        static_cast<unsigned long>(d.windows_still), static_cast<unsigned long>(d.windows_dropped),
        static_cast<unsigned long>(d.windows_classified),
        static_cast<unsigned long>(d.windows_rejected), static_cast<unsigned long>(d.gestures),
        static_cast<unsigned long>(a.postures_transitional),
        static_cast<unsigned long>(a.postures_in_gesture),
        static_cast<unsigned long>(a.postures_superseded), d.defects.summary().c_str());
    line += buf;
  } else if (dynamic_dropped_without_model_) {
    line += "; dynamic frames dropped without a gesture model: " +
            std::to_string(dynamic_dropped_without_model_);
  }
  return line + lost;
}

void ClassifierNode::onStatusTimer(const ros::WallTimerEvent&) {
  ROS_INFO_NAMED("classifier", "classifier: %s", statusLine().c_str());
}

}  // namespace sign_hand
