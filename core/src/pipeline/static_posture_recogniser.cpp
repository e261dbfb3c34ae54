#include "sign_hand/pipeline/static_posture_recogniser.h"

#include <cmath>
#include <stdexcept>

namespace sign_hand::core {

StaticPostureRecogniser::StaticPostureRecogniser(std::unique_ptr<PostureClassifier> classifier,
                                                 const StaticRecogniserOptions& options)
    : classifier_(std::move(classifier)),
      options_(options),
      order_(options.order),
      averager_(options.average_window_s),
      debouncer_(options.debounce) {
  if (!classifier_ || !classifier_->trained())
    throw std::invalid_argument("static recogniser needs a trained classifier");
  feature_ = makePostureFeature(classifier_->featureName());
  if (feature_->dimension() != classifier_->featureDimension())
    throw std::invalid_argument("model feature '" + classifier_->featureName() +
                                "' has dimension " +
                                std::to_string(classifier_->featureDimension()) +
                                ", the feature computes " + std::to_string(feature_->dimension()));
  features_.resize(static_cast<std::size_t>(feature_->dimension()));
}

bool StaticPostureRecogniser::movesLikeATransition(const HandFrame& f) const {
  const double limit = options_.rearm_speed * options_.rearm_speed;
  int moving = f.palm_velocity.squaredNorm() >= limit ? 1 : 0;
  for (const Finger& fi : f.fingers) moving += fi.tip_velocity.squaredNorm() >= limit ? 1 : 0;
  return moving >= options_.rearm_moving_parts;
}

// One fingertip's tracking blip (blip_rise_s): the fingertip jumped, nothing else moves fast.
bool StaticPostureRecogniser::blips(const HandFrame& f) {
  const double limit = options_.rearm_speed * options_.rearm_speed;
  if (f.palm_velocity.squaredNorm() >= limit) return false;
  int fast = -1;
  for (std::size_t k = 0; k < f.fingers.size(); ++k) {
    if (f.fingers[k].tip_velocity.squaredNorm() < limit) continue;
    if (fast >= 0) return false;
    fast = static_cast<int>(k);
  }
  if (fast < 0 && blip_tip_ < 0) return false;  // (with one: the blip's tail, under rearm_speed)
  if (fast >= 0 && fast != blip_tip_) {
    if (blip_tip_ >= 0 ||
        f.stamp - tip_calm_[static_cast<std::size_t>(fast)] > options_.blip_rise_s)
      return false;
    blip_tip_ = fast;
    blip_since_ = f.stamp;
  }
  return f.stamp - blip_since_ <= options_.blip_ride_out_s;
}

void StaticPostureRecogniser::reset() {
  order_.reset();
  averager_.reset();
  debouncer_.reset();
  last_answer_.reset();
  in_still_run_ = false;
  drift_since_ = -1.0;
  blip_tip_ = -1;
  tip_calm_.fill(-1e300);
}

std::optional<RecognisedPosture> StaticPostureRecogniser::process(const HandFrame& frame) {
  // The stream order of valid frames only (an invalid frame says nothing about the hand).
  const FrameDefect defect = validateFrame(frame, options_.validation);
  return process(frame, defect,
                 defect == FrameDefect::kNone ? order_.check(frame) : StreamVerdict::kInOrder);
}

std::optional<RecognisedPosture> StaticPostureRecogniser::process(const HandFrame& frame,
                                                                  StreamVerdict order) {
  return process(frame, validateFrame(frame, options_.validation), order);
}

std::optional<RecognisedPosture> StaticPostureRecogniser::process(const HandFrame& frame,
                                                                  FrameDefect defect,
                                                                  StreamVerdict order) {
  ++counters_.frames;
  if (defect == FrameDefect::kNone) {
    if (order == StreamVerdict::kOutOfOrder) defect = FrameDefect::kTimeBackwards;
    if (order == StreamVerdict::kDiscontinuity) {
      // A new stream (clock step, future stamp, restarted ids): nothing held before it can
      // be averaged or debounced with what follows. Start afresh with this frame.
      ++counters_.discontinuities;
      averager_.reset();
      debouncer_.reset();
      in_still_run_ = false;
    }
  }
  if (defect != FrameDefect::kNone) {
    counters_.defects.add(defect);
    // An out-of-order frame says nothing about the hand; a missing hand breaks the hold.
    if (defect != FrameDefect::kTimeBackwards) {
      in_still_run_ = false;
      averager_.reset();
      debouncer_.addGap(frame.stamp, PostureDebouncer::Gap::kAbsence);
    }
    return std::nullopt;
  }
  const bool still = options_.gate.isStill(frame);
  const double calm = options_.gate.max_speed * options_.gate.max_speed;
  for (std::size_t k = 0; k < frame.fingers.size() && k < tip_calm_.size(); ++k)
    if (frame.fingers[k].tip_velocity.squaredNorm() < calm && blip_tip_ != static_cast<int>(k))
      tip_calm_[k] = frame.stamp;
  if (!still) {
    ++counters_.moving;
    if (in_still_run_ && options_.blip_ride_out_s > 0.0 && blips(frame)) {
      ++counters_.blips_ridden_out;
      return std::nullopt;
    }
    blip_tip_ = -1;
    // The drift of a held hand (every part slower than a transition, briefly): skipped.
    if (in_still_run_ && options_.drift_ride_out_s > 0.0 &&
        StaticGate::maxSpeed(frame) < options_.rearm_speed) {
      if (drift_since_ < 0.0) drift_since_ = frame.stamp;
      if (frame.stamp - drift_since_ <= options_.drift_ride_out_s) {
        ++counters_.drift_ridden_out;
        return std::nullopt;
      }
    }
    in_still_run_ = false;
    drift_since_ = -1.0;
    averager_.reset();
    debouncer_.addGap(frame.stamp, movesLikeATransition(frame) ? PostureDebouncer::Gap::kMotion
                                                               : PostureDebouncer::Gap::kDrift);
    return std::nullopt;
  }
  in_still_run_ = true;
  drift_since_ = -1.0;
  blip_tip_ = -1;
  std::optional<HandFrame> averaged = averager_.add(frame);
  if (!averaged) return std::nullopt;

  feature_->compute(*averaged, features_.data());
  for (double v : features_) {
    if (!std::isfinite(v)) {
      counters_.defects.add(FrameDefect::kNonFinite);
      return std::nullopt;
    }
  }
  const Prediction p = classifier_->predict(features_.data());
  last_answer_ = p;
  ++counters_.classified;
  if (p.rejected) ++counters_.rejected_answers;

  std::optional<PostureEvent> ev = debouncer_.addAnswer(p.rejected ? -1 : p.label, p.confidence);
  if (!ev) return std::nullopt;
  RecognisedPosture out;
  out.rejected = ev->rejected;
  out.label_index = ev->label;
  out.label =
      ev->rejected ? std::string() : classifier_->classNames()[static_cast<std::size_t>(ev->label)];
  out.confidence = ev->confidence;
  out.frame_id = frame.frame_id;
  out.stamp = frame.stamp;
  if (out.rejected)
    ++counters_.rejected_events;
  else
    ++counters_.events;
  return out;
}

}  // namespace sign_hand::core
