#include "sign_hand/pipeline/recognition_arbiter.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

namespace sign_hand::core {
namespace {

// One row per DropReason, in its order: the observer's name and the counter it adds to.
struct DropReasonRow {
  DropReason reason;
  const char* name;
  std::uint64_t ArbiterCounters::*counter;
};
constexpr DropReasonRow kDropReasons[] = {
    {DropReason::kMovedOn, "transitional: moved on", &ArbiterCounters::postures_transitional},
    {DropReason::kHandGone, "transitional: hand gone", &ArbiterCounters::postures_transitional},
    {DropReason::kNewStillRun, "transitional: new still run",
     &ArbiterCounters::postures_transitional},
    {DropReason::kMovementStarted, "transitional: a movement started",
     &ArbiterCounters::postures_transitional},
    {DropReason::kAnsweredOutside, "transitional: answered outside a still run",
     &ArbiterCounters::postures_transitional},
    {DropReason::kSmoothRise, "transitional: smooth rise", &ArbiterCounters::postures_transitional},
    {DropReason::kSteadyMotion, "transitional: steady motion",
     &ArbiterCounters::postures_transitional},
    {DropReason::kCautiousRising, "cautious: rising", &ArbiterCounters::postures_transitional},
    {DropReason::kCautiousSteady, "cautious: steady motion",
     &ArbiterCounters::postures_transitional},
    {DropReason::kStreamEnded, "transitional: stream ended",
     &ArbiterCounters::postures_transitional},
    {DropReason::kInGesture, "in gesture", &ArbiterCounters::postures_in_gesture},
    {DropReason::kOutsideSpace, "outside space", &ArbiterCounters::postures_outside_space},
    {DropReason::kAfterGlitch, "after glitch", &ArbiterCounters::postures_after_glitch},
    {DropReason::kSuperseded, "superseded", &ArbiterCounters::postures_superseded},
};

constexpr bool rowsInOrder() {
  int k = 0;
  for (const DropReasonRow& row : kDropReasons)
    if (static_cast<int>(row.reason) != k++) return false;
  return true;
}
static_assert(rowsInOrder() &&
                  std::size(kDropReasons) == static_cast<std::size_t>(DropReason::kSuperseded) + 1,
              "kDropReasons: one row per DropReason, in its order");

const DropReasonRow& rowOf(DropReason reason) {
  return kDropReasons[static_cast<std::size_t>(reason)];
}

}  // namespace

const char* dropReasonName(DropReason reason) { return rowOf(reason).name; }

RecognitionArbiter::RecognitionArbiter(const ArbiterOptions& options) : options_(options) {
  const auto& o = options_;
  if (!(o.hold_s >= 0.0) || !(o.slack_s >= 0.0) || !(o.onset_frames >= 2) ||
      !(o.min_moving_parts >= 0) || !(o.onset_rise >= 0.0) || !(o.onset_monotony >= 0.0) ||
      !(o.onset_speed >= 0.0) || !(o.gesture_motion_s > 0.0) || !(o.gesture_palm_travel_m >= 0.0) ||
      !(o.motion_break_s >= 0.0) || !(o.absence_break_s >= 0.0) || !(o.drift_break_max_s >= 0.0) ||
      !(o.fast_break_s >= 0.0) || !(o.max_palm_distance_m > 0.0) || !(o.max_palm_angle_rad > 0.0) ||
      !(o.wobble_speed >= 0.0) || !(o.wobble_max_s >= 0.0) || !(o.reshape_speed >= 0.0) ||
      !(o.transition_shape_lead_s >= 0.0))
    throw std::invalid_argument(
        "RecognitionArbiter: hold_s, slack_s, onset_rise, onset_monotony, onset_speed, "
        "gesture_palm_travel_m and "
        "motion_break_s, wobble_speed, wobble_max_s, reshape_speed and transition_shape_lead_s "
        "must be >= 0, "
        "gesture_motion_s, "
        "max_palm_distance_m and max_palm_angle_rad > 0, onset_frames >= 2");
  if (!(o.cautious_wait_s >= 0.0) || !(o.rise_fit_frames >= 3) || !(o.rise_fit_slope >= 0.0) ||
      !(o.rise_fit_max_slope >= o.rise_fit_slope) ||
      !(o.rise_fit_r2 >= 0.0 && o.rise_fit_r2 <= 1.0) || !(o.rise_fit_speed >= 0.0))
    throw std::invalid_argument(
        "RecognitionArbiter: cautious_wait_s, rise_fit_slope and rise_fit_speed must be >= 0, "
        "rise_fit_r2 in 0..1, rise_fit_frames >= 3, rise_fit_max_slope >= rise_fit_slope");
  if (!(o.steady_frames >= 2) || !(o.steady_speed >= 0.0) || !(o.steady_wait_s >= 0.0))
    throw std::invalid_argument(
        "RecognitionArbiter: steady_frames must be >= 2, steady_speed and steady_wait_s >= 0");
  std::size_t from = 0;
  while (from <= o.cautious_labels.size()) {
    const std::size_t comma = std::min(o.cautious_labels.find(',', from), o.cautious_labels.size());
    const std::string label = o.cautious_labels.substr(from, comma - from);
    if (!label.empty()) cautious_.push_back(label);
    from = comma + 1;
  }
}

bool RecognitionArbiter::cautious(const std::string& label) const {
  return std::find(cautious_.begin(), cautious_.end(), label) != cautious_.end();
}

// A line fitted to one fingertip's speed relative to the palm over the newest rise_fit_frames
// frames (at least 3): its slope (m/s per s) and the share of the variance it explains.
bool RecognitionArbiter::lineFit(std::size_t part, double* slope, double* r2) const {
  const std::size_t n = fit_speeds_.size();
  if (n < 3) return false;
  double mid = 0.0, sxx = 0.0;  // over the frames' stamps (the frame rate varies)
  for (double t : fit_stamps_) mid += t / static_cast<double>(n);
  for (double t : fit_stamps_) sxx += (t - mid) * (t - mid);
  if (!(sxx > 0.0)) return false;
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) mean += fit_speeds_[k][part] / static_cast<double>(n);
  double sxy = 0.0, syy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dy = fit_speeds_[k][part] - mean;
    sxy += (fit_stamps_[k] - mid) * dy;
    syy += dy * dy;
  }
  *slope = sxy / sxx;  // m/s per s
  *r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 0.0;
  return true;
}

// Some fingertip's speed relative to the palm over the newest rise_fit_frames frames lies on a
// rising line (slope rise_fit_slope or more, explaining rise_fit_r2 of its variance) and has
// reached rise_fit_speed: the smooth start of a movement, which the 7 Hz swing of jitter and the
// slow wander of a held hand are not.
bool RecognitionArbiter::risesSmoothly() const {
  const std::size_t n = fit_speeds_.size();
  if (static_cast<int>(n) < options_.rise_fit_frames) return false;
  const std::size_t recent = std::min<std::size_t>(n, 6);
  for (std::size_t part = 0; part < kFingerCount; ++part) {
    double newest = 0.0;
    for (std::size_t k = n - recent; k < n; ++k)
      newest += fit_speeds_[k][part] / static_cast<double>(recent);
    if (newest < options_.rise_fit_speed) continue;
    double slope = 0.0, r2 = 0.0;
    if (!lineFit(part, &slope, &r2)) return false;
    if (slope >= options_.rise_fit_slope && slope <= options_.rise_fit_max_slope &&
        r2 >= options_.rise_fit_r2)
      return true;
  }
  return false;
}

// Some fingertip (not one that blipped: a tracking fault's jump) has moved one way against the
// palm over the newest steady_frames frames: the mean of its relative velocity reaches
// steady_speed.
bool RecognitionArbiter::movesSteadily() const {
  if (!(options_.steady_speed > 0.0) ||
      static_cast<int>(steady_velocities_.size()) < options_.steady_frames)
    return false;
  for (std::size_t part = 0; part < kFingerCount; ++part) {
    if (blipped_[part]) continue;
    Vec3 sum = Vec3::Zero();
    for (const PartVelocities& v : steady_velocities_) sum += v[part];
    if (sum.norm() / static_cast<double>(steady_velocities_.size()) >= options_.steady_speed)
      return true;
  }
  return false;
}

bool RecognitionArbiter::covers(const SpottedGesture& g, double stamp) const {
  return stamp >= g.first_stamp - options_.slack_s && stamp <= g.last_stamp + options_.slack_s;
}

// The movement that just ended (the hand came to rest at still_since_): long, with the palm in
// place, is a gesture changing its handshape.
bool RecognitionArbiter::gestureBeforeHold() const {
  if (motion_.empty() || motion_last_ - motion_start_ < options_.gesture_motion_s) return false;
  // The shape began to change together with the palm (within transition_shape_lead_s) and for
  // less than gesture_motion_s: a transition's end, even when the movement before it ran on
  // from a gesture without a rest (the palm may travel only 12 mm between the two).
  if (shape_since_ >= 0.0 && palm_lead_ < options_.transition_shape_lead_s &&
      shape_last_ - shape_since_ < options_.gesture_motion_s)
    return false;
  return palmTravel() <= options_.gesture_palm_travel_m;
}

// How far the palm was, in the movement's latest gesture_motion_s, from where it came to rest.
double RecognitionArbiter::palmTravel() const {
  double travel = 0.0;
  if (motion_.empty()) return travel;
  const Vec3& end = motion_.back().palm;
  for (const Moving& m : motion_) travel = std::max(travel, (m.palm - end).norm());
  return travel;
}

// The shape's movement (fingertips relative to the palm over the gate) and the palm's: a run of
// shape movement ends at a dip of shape_dip_s with every fingertip under the gate (a transition
// starts from rest, and a gesture's end comes to rest: both dip); each time the palm starts to
// move (crosses the gate), how long the shape had been moving already.
void RecognitionArbiter::noteShapeAndPalm(const HandFrame& frame, double shape_speed) {
  const double gate = options_.gate.max_speed;
  if (shape_speed >= gate) {
    if (shape_since_ < 0.0 ||
        (shape_quiet_since_ >= 0.0 && frame.stamp - shape_quiet_since_ >= options_.shape_dip_s)) {
      shape_since_ = frame.stamp;
      palm_lead_ = std::numeric_limits<double>::infinity();
    }
    shape_quiet_since_ = -1.0;
    shape_last_ = frame.stamp;
  } else if (shape_quiet_since_ < 0.0) {
    shape_quiet_since_ = frame.stamp;
  }
  const bool palm_moving = frame.palm_velocity.norm() >= gate;
  if (palm_moving && !palm_moving_) {
    const bool in_run =
        shape_since_ >= 0.0 &&
        (shape_quiet_since_ < 0.0 || frame.stamp - shape_quiet_since_ < options_.shape_dip_s);
    palm_lead_ = std::min(palm_lead_, in_run ? frame.stamp - shape_since_ : 0.0);
  }
  palm_moving_ = palm_moving;
}

// The movement that just ended changed the handshape for gesture_motion_s or more without a
// break, and the palm started to move only after the shape had been changing for
// gesture_shape_lead_s: a gesture's reshaping during which the signer re-placed the hand (a
// transition moves the palm and the shape together from rest).
bool RecognitionArbiter::reshapedBeforePalmMoved() const {
  if (shape_since_ < 0.0 || !(options_.gesture_shape_lead_s > 0.0)) return false;
  return shape_last_ - shape_since_ >= options_.gesture_motion_s &&
         palm_lead_ >= options_.gesture_shape_lead_s &&
         palmTravel() <= options_.gesture_replace_travel_m;
}

void RecognitionArbiter::observe(const HandFrame& frame) {
  ++counters_.frames;
  have_frame_ = true;
  newest_id_ = frame.frame_id;
  newest_stamp_ = frame.stamp;
  const bool usable = validateFrame(frame, options_.validation) == FrameDefect::kNone;
  usable_ = usable;
  if (!usable) {
    // No hand. A short dropout inside a hold (the device lost the hand for a few frames) is
    // ridden out: the hold goes on, completing on the next usable frame; a longer one breaks it.
    // (A dropout in the middle of a movement does not end the movement.) A hand gone for
    // absence_break_s ends the holds waiting for completion.
    if (absent_since_ < 0.0) absent_since_ = frame.stamp;
    if (still_ && frame.stamp - absent_since_ <= options_.dropout_max_s) {
      noteExcursion(frame.stamp);
      updateEntries();
      return;
    }
    movement_absent_ = true;
    if (frame.stamp - absent_since_ > options_.shape_dip_s) shape_since_ = -1.0;
    if (frame.stamp - absent_since_ >= options_.absence_break_s)
      breakWaitingHolds(DropReason::kHandGone);
    still_ = false;
    excursion_since_ = -1.0;
    run_speeds_.clear();
    fit_speeds_.clear();
    steady_velocities_.clear();
    fit_stamps_.clear();
    updateEntries();
    return;
  }
  absent_since_ = -1.0;
  const double speed = StaticGate::maxSpeed(frame);
  double shape_speed = 0.0;  // fastest fingertip relative to the palm
  for (const Finger& fi : frame.fingers)
    shape_speed = std::max(shape_speed, (fi.tip_velocity - frame.palm_velocity).norm());
  noteShapeAndPalm(frame, shape_speed);
  bool wobble = false;  // an excursion of a held hand: the hold goes on
  if (still_ && speed >= options_.gate.max_speed) {
    wobble = ridesOut(frame, shape_speed);
    if (wobble) noteExcursion(frame.stamp);
  } else if (still_ && excursion_last_ >= 0.0) {
    quiet_since_ = frame.stamp;  // the first still frame after an excursion
    quiet_first_id_ = frame.frame_id;
    excursion_last_ = -1.0;
  }
  if (speed < options_.gate.max_speed) {
    excursion_since_ = -1.0;
    blip_part_ = -1;
  }
  for (std::size_t k = 0; k < frame.fingers.size() && k < tip_calm_.size(); ++k)
    if (frame.fingers[k].tip_velocity.norm() < options_.gate.max_speed) tip_calm_[k] = frame.stamp;
  if (speed >= options_.gate.max_speed && !wobble) {
    // (Still time without the excursions the hold rode out.)
    if (still_ && still_last_ - still_since_ - run_excursions_s_ >= options_.motion_break_s) {
      motion_.clear();  // a real rest lay between: a new movement starts here
      motion_last_ = -1e300;
    }
    still_ = false;
    excursion_since_ = -1.0;
    blip_part_ = -1;
    run_speeds_.clear();
    fit_speeds_.clear();
    steady_velocities_.clear();
    fit_stamps_.clear();
    // Faster than drift for fast_break_s: the hand is moving on (a transition); answers that
    // had not completed their hold were transitional handshapes.
    if (speed >= options_.wobble_speed) {
      if (fast_since_ < 0.0) fast_since_ = frame.stamp;
      if (frame.stamp - fast_since_ >= options_.fast_break_s)
        breakWaitingHolds(DropReason::kMovedOn);
    } else {
      fast_since_ = -1.0;
    }
    int fast_parts = frame.palm_velocity.norm() >= options_.wobble_speed ? 1 : 0;
    for (const Finger& fi : frame.fingers)
      fast_parts += fi.tip_velocity.norm() >= options_.wobble_speed ? 1 : 0;
    movement_parts_ = std::max(movement_parts_, fast_parts);
    int reshaping = 0;
    for (const Finger& fi : frame.fingers)
      reshaping += (fi.tip_velocity - frame.palm_velocity).norm() >= options_.reshape_speed;
    movement_reshaped_ = movement_reshaped_ || reshaping >= options_.min_moving_parts;
    if (motion_last_ < -1e299) motion_start_ = frame.stamp;
    motion_last_ = frame.stamp;
    motion_.push_back({frame.stamp, frame.palm_position});
    while (!motion_.empty() && motion_.front().stamp < frame.stamp - options_.gesture_motion_s)
      motion_.pop_front();
    updateEntries();
    return;
  }
  fast_since_ = -1.0;
  if (!still_) {
    still_ = true;
    ++run_;
    still_since_ = frame.stamp;
    still_first_id_ = frame.frame_id;
    quiet_since_ = frame.stamp;
    quiet_first_id_ = frame.frame_id;
    run_excursions_s_ = 0.0;
    excursion_last_ = -1.0;
    blipped_.fill(false);
    blip_since_answer_ = false;
    run_in_gesture_ = gestureBeforeHold() || reshapedBeforePalmMoved();
    run_after_glitch_ = !movement_absent_ && movement_parts_ < options_.min_moving_parts;
    // An answer whose hold was interrupted by drift only (the static recogniser does not answer
    // again for the same posture then): its hold starts over with this run.
    // A hold that was waiting on a movement starting (the onset rule kept it from completing)
    // does not start over: that movement is what broke it.
    for (Entry& e : queue_)
      if (!e.complete && !e.broken && !e.onset_held &&
          frame.stamp - e.run_start < options_.drift_break_max_s + options_.hold_s) {
        e.run = run_;
        // The stillness before the drift counts: the hold needs hold_s of still time in all
        // (restarting from zero kept drifting holds waiting 0.5-0.8 s).
        e.run_start = still_since_ - std::max(0.0, still_last_ - e.run_start);
        e.in_gesture = e.in_gesture || run_in_gesture_;
      } else if (!e.complete && !e.broken) {
        e.broken = true;
        e.why = e.onset_held ? DropReason::kMovementStarted : DropReason::kNewStillRun;
      }
  }
  // Onset: a fingertip whose speed relative to the palm has kept rising over the last
  // onset_frames (a minimum-jerk movement leaving rest: the handshape starts to change, or the
  // forearm starts to roll), unlike the tremor of a held hand, which rises and falls within a
  // few frames. Relative to the palm, because the whole hand moving together (the signer
  // re-placing a held posture by a few mm) carries the held handshape unchanged: it is neither
  // a gesture leaving its handshape nor a transition to another posture (both change the shape
  // or turn the hand), and counting it kept 3 % of the holds waiting 0.3-0.6 s for it to end.
  PartSpeeds now{};
  for (std::size_t k = 0; k < frame.fingers.size() && k < now.size(); ++k)
    now[k] = (frame.fingers[k].tip_velocity - frame.palm_velocity).norm();
  if (run_speeds_.empty()) {
    run_min_speeds_ = now;
    run_peak_speeds_ = now;
    run_falls_.fill(0.0);
  }
  run_speeds_.push_back(now);
  fit_speeds_.push_back(now);
  // (As vectors too: a fingertip moving one way, which the jitter's swing is not.)
  PartVelocities relative{};
  for (std::size_t k = 0; k < frame.fingers.size() && k < relative.size(); ++k)
    relative[k] = frame.fingers[k].tip_velocity - frame.palm_velocity;
  steady_velocities_.push_back(relative);
  while (static_cast<int>(steady_velocities_.size()) > options_.steady_frames)
    steady_velocities_.pop_front();
  fit_stamps_.push_back(frame.stamp);
  while (static_cast<int>(fit_speeds_.size()) > options_.rise_fit_frames) {
    fit_speeds_.pop_front();
    fit_stamps_.pop_front();
  }
  while (static_cast<int>(run_speeds_.size()) > options_.onset_frames) run_speeds_.pop_front();
  // A fingertip's speed risen from its lowest in the run (over its newest few frames), and
  // whether it rose smoothly (a slow start) or swung (jitter).
  run_trend_ = false;
  run_smooth_trend_ = false;
  const std::size_t recent = std::min<std::size_t>(run_speeds_.size(), 6);
  for (std::size_t part = 0; part < now.size(); ++part) {
    if (now[part] < run_min_speeds_[part]) {
      run_min_speeds_[part] = run_peak_speeds_[part] = now[part];
      run_falls_[part] = 0.0;
    }
    run_peak_speeds_[part] = std::max(run_peak_speeds_[part], now[part]);
    run_falls_[part] = std::max(run_falls_[part], run_peak_speeds_[part] - now[part]);
    if (blipped_[part]) continue;
    double mean = 0.0;
    for (std::size_t k = 0; k < recent; ++k)
      mean += run_speeds_[run_speeds_.size() - 1 - k][part] / static_cast<double>(recent);
    if (mean - run_min_speeds_[part] < options_.trend_rise) continue;
    run_trend_ = true;
    // ... and on a line (rise_fit_r2): a burst of jitter or a fingertip jumping just as the
    // wait ends has risen without falling back yet too (that lost 1 % of the postures).
    double slope = 0.0, r2 = 0.0;
    const bool line = lineFit(part, &slope, &r2) && slope > 0.0 && r2 >= options_.rise_fit_r2;
    run_smooth_trend_ = run_smooth_trend_ || (run_falls_[part] <= options_.trend_fall_max &&
                                              mean >= options_.onset_speed && line);
  }
  // A frame over the gate completes a hold when the hand drifts as a whole (its shape is
  // still), or only a blipping fingertip is over it, or no part shows a movement starting.
  run_onset_ = false;
  if (!run_onset_ && static_cast<int>(run_speeds_.size()) == options_.onset_frames) {
    // Either the speed rose step by step (most steps), or it has risen and stays up: the
    // newest third of the frames all at onset_speed or more, their mean onset_rise over the
    // oldest third's (a slow start levels off near the gate, as the index of "click" does,
    // which breaks the step count; a tremor burst falls back within a few frames).
    const std::size_t n = run_speeds_.size(), third = std::max<std::size_t>(1, n / 3);
    for (std::size_t part = 0; part < now.size() && !run_onset_; ++part) {
      if (blipped_[part]) continue;  // a tracking fault's jump, not a movement starting
      const double last = run_speeds_.back()[part], first = run_speeds_.front()[part];
      if (last < options_.onset_speed) continue;
      double old_mean = 0.0, new_mean = 0.0, new_min = last;
      for (std::size_t k = 0; k < third; ++k) {
        old_mean += run_speeds_[k][part] / third;
        new_mean += run_speeds_[n - 1 - k][part] / third;
        new_min = std::min(new_min, run_speeds_[n - 1 - k][part]);
      }
      if (new_min >= options_.onset_speed && new_mean - old_mean >= options_.onset_rise) {
        run_onset_ = true;
        break;
      }
      if (last - first < options_.onset_rise) continue;
      int rising = 0;
      for (std::size_t k = 1; k < n; ++k)
        rising += run_speeds_[k][part] >= run_speeds_[k - 1][part];
      run_onset_ = rising >= options_.onset_monotony * (options_.onset_frames - 1);
    }
  }
  in_space_ = inSigningSpace(frame);
  still_last_ = frame.stamp;
  updateEntries();
}

void RecognitionArbiter::noteExcursion(double stamp) {
  if (excursion_last_ >= 0.0) run_excursions_s_ += stamp - excursion_last_;
  excursion_last_ = stamp;
}

// A frame over the gate inside a hold: is it an excursion the hold rides out (see blip_max_s)?
bool RecognitionArbiter::ridesOut(const HandFrame& frame, double shape_speed) {
  if (excursion_since_ < 0.0) {
    excursion_since_ = frame.stamp;
    blip_part_ = -1;
    excursion_rigid_ = true;
  }
  excursion_rigid_ = excursion_rigid_ && shape_speed < options_.gate.max_speed;
  if (frame.palm_velocity.norm() >= options_.wobble_speed) return false;
  int fast = -1, fast_count = 0;
  for (std::size_t k = 0; k < frame.fingers.size(); ++k)
    if (frame.fingers[k].tip_velocity.norm() >= options_.wobble_speed) {
      fast = static_cast<int>(k);
      ++fast_count;
    }
  if (fast_count > 1) return false;
  if (fast_count == 1) {
    if (blip_part_ != fast) {
      // A blip starts abruptly: under the gate a moment ago. One part speeding up slowly is a
      // movement (a gesture's finger), and a second part jumping is no single fault.
      if (blip_part_ >= 0 ||
          frame.stamp - tip_calm_[static_cast<std::size_t>(fast)] > options_.blip_rise_s)
        return false;
      blip_part_ = fast;
      blipped_[static_cast<std::size_t>(fast)] = true;
      blip_since_answer_ = true;
    }
  }
  const double lasted = frame.stamp - excursion_since_;
  if (blip_part_ >= 0) return lasted <= options_.blip_max_s;
  if (excursion_rigid_)
    return lasted <= std::max(options_.rigid_drift_max_s, options_.wobble_max_s);
  return lasted <= options_.wobble_max_s;
}

bool RecognitionArbiter::inSigningSpace(const HandFrame& frame) const {
  const double d = frame.palm_position.norm();
  if (!(d > 0.0) || d > options_.max_palm_distance_m) return false;
  return frame.palm_position.y() / d >=
         std::cos(options_.max_palm_angle_rad);  // +y: the device's axis, up
}

void RecognitionArbiter::breakWaitingHolds(DropReason why) {
  for (Entry& e : queue_)
    if (!e.complete && !e.broken) {
      e.broken = true;
      e.why = why;
    }
}

void RecognitionArbiter::drop(const Entry& e, DropReason why) {
  const DropReasonRow& row = rowOf(why);
  ++(counters_.*row.counter);
  if (drop_observer_) drop_observer_(e.out, row.name);
}

std::optional<DropReason> RecognitionArbiter::refused(const Entry& e) const {
  if (e.in_gesture) return DropReason::kInGesture;
  if (e.outside_space) return DropReason::kOutsideSpace;
  if (e.after_glitch) return DropReason::kAfterGlitch;
  return std::nullopt;
}

void RecognitionArbiter::updateEntries() {
  for (Entry& e : queue_) {
    if (e.complete) continue;
    if (!still_ || e.run != run_) continue;  // broken: dropped by release()
    const double held = newest_stamp_ - e.run_start;
    // A handshape that begins gestures (the open hand) uses the whole look-ahead, then is dropped
    // if a fingertip has started to move smoothly: the gesture's first movement.
    if (held < options_.hold_s || !usable_) continue;
    const bool waited = held >= options_.hold_s + options_.trend_wait_s - 1e-6;
    const bool careful = cautious(e.out.posture.label);
    if (e.trend && waited && run_smooth_trend_) {
      // The rise seen at hold_s went on smoothly: a gesture (or a transition) leaving the
      // handshape, not a posture.
      e.broken = true;
      e.why = DropReason::kSmoothRise;
      continue;
    }
    if (run_trend_ && !waited) e.trend = true;
    // A handshape that begins gestures (the open hand) uses the whole look-ahead, then is dropped
    // if a fingertip has started to move smoothly: the gesture's first movement.
    // It is decided then, within the latency budget: a movement starting (onset, or the smooth
    // rise) drops it, else it goes out.
    bool decide = false;
    if (careful) {
      if (held < options_.hold_s + options_.cautious_wait_s - 1e-6) continue;
      if (risesSmoothly()) {
        e.broken = true;
        e.why = DropReason::kCautiousRising;
        continue;
      }
      // Moving one way: wait the whole steady_wait_s (a jitter burst turns within it, a
      // movement starting goes on), then decide by the motion at its end.
      const bool steady = movesSteadily();
      e.steady = e.steady || steady;
      if (e.steady &&
          held < options_.hold_s + options_.cautious_wait_s + options_.steady_wait_s - 1e-6)
        continue;
      if (steady) {
        e.broken = true;
        e.why = DropReason::kCautiousSteady;
        continue;
      }
      decide = true;
    }
    // Any other posture is checked for a fingertip moving one way as its hold completes (the
    // roll of "ok" leaving the held 9 moves the fingertips against the palm), likewise.
    if (!careful && (decide || ((!run_onset_ || e.trend) && (!run_trend_ || waited)))) {
      const bool steady = movesSteadily();
      e.steady = e.steady || steady;
      if (e.steady && held < options_.hold_s + options_.steady_wait_s - 1e-6) continue;
      if (steady) {
        e.broken = true;
        e.why = DropReason::kSteadyMotion;
        continue;
      }
    }
    if (decide || ((!run_onset_ || e.trend) && (!run_trend_ || waited))) {
      e.outside_space = !in_space_;
      e.complete = true;
      e.out.posture.frame_id = newest_id_;
      e.out.posture.stamp = newest_stamp_;
      e.out.hold_complete_stamp = newest_stamp_;
      e.out.hold_stable_stamp = still_since_;
    } else {
      // Held long enough, kept waiting by a movement starting smoothly (a drift burst jumps).
      e.onset_held = e.onset_held || risesSmoothly();
    }
  }
}

void RecognitionArbiter::addPosture(const RecognisedPosture& posture) {
  ++counters_.postures_in;
  Entry e;
  e.out.posture = posture;
  if (still_ && have_frame_) {
    e.run = run_;
    e.in_gesture = run_in_gesture_;
    // Back from a glitch to the posture answered before it, which has not gone out (the glitch
    // broke its hold): that is the posture, not a glitch.
    // (Not when that answer was a gesture's held handshape: the movement of one part since
    // then, the gesture's own finger, does not make it a posture.)
    e.after_glitch = run_after_glitch_ && !(posture.label == last_answer_label_ &&
                                            !last_answer_emitted_ && !last_answer_in_gesture_);
    // The same handshape again after the whole hand moved with its shape unchanged (no two
    // fingertips at reshape_speed against the palm: the signer re-placing the hand mid-gesture,
    // which re-arms the recogniser): still that gesture's held handshape.
    if (!movement_absent_ && !movement_reshaped_ && last_answer_in_gesture_ &&
        posture.label == last_answer_label_)
      e.in_gesture = true;
    // A new label in a hold that rode out a fingertip's blip since its posture went out: the
    // shape changed by that one part alone (the finger left at its neighbour's place).
    e.after_glitch =
        e.after_glitch || (blip_since_answer_ && last_answer_run_ == run_ && last_answer_emitted_ &&
                           !last_answer_label_.empty() && posture.label != last_answer_label_);
    // The hold the answer saw starts after the latest excursion (a fingertip misplaced by a
    // tracking fault is back); its clock counts the whole run (the hand was held throughout).
    e.out.hold_first_frame_id = quiet_first_id_;
    e.out.hold_first_stamp = quiet_since_;
    e.run_start = still_since_;
  } else {
    // Answered outside a still run the arbiter saw (its gate disagrees): a run of its own,
    // which is already over.
    e.run = ~std::uint64_t{0};
    e.out.hold_first_frame_id = posture.frame_id;
    e.out.hold_first_stamp = posture.stamp;
    e.run_start = posture.stamp;
    e.broken = true;
    e.why = DropReason::kAnsweredOutside;
  }
  queue_.push_back(e);
  // The movement into the next answered hold starts here.
  movement_parts_ = 0;
  movement_reshaped_ = false;
  blip_since_answer_ = false;
  movement_absent_ = false;
  last_answer_run_ = still_ ? run_ : 0;
  last_answer_label_ = posture.label;
  last_answer_emitted_ = false;
  last_answer_in_gesture_ = e.in_gesture;
  updateEntries();
}

std::vector<ArbitratedPosture> RecognitionArbiter::addGesture(const SpottedGesture& gesture) {
  std::vector<ArbitratedPosture> before;
  for (auto it = queue_.begin(); it != queue_.end();) {
    if (covers(gesture, it->out.hold_first_stamp)) {
      drop(*it, DropReason::kSuperseded);
      it = queue_.erase(it);
    } else if (it->complete && it->out.hold_first_stamp < gesture.first_stamp) {
      if (const auto why = refused(*it))
        drop(*it, *why);
      else
        before.push_back(it->out);
      it = queue_.erase(it);
    } else {
      ++it;
    }
  }
  counters_.postures_released += before.size();
  return before;
}

std::vector<ArbitratedPosture> RecognitionArbiter::release(
    const std::optional<SpottedGesture>& pending) {
  std::vector<ArbitratedPosture> out;
  while (!queue_.empty()) {
    Entry& e = queue_.front();
    if (!e.complete) {
      if (!e.broken) break;  // the hold is still building up (or drifting)
      drop(e, e.why);
      queue_.pop_front();
      continue;
    }
    if (const auto why = refused(e)) {
      drop(e, *why);
      queue_.pop_front();
      continue;
    }
    if (pending && covers(*pending, e.out.hold_first_stamp)) break;  // later ones wait too
    if (e.out.posture.label == last_answer_label_) last_answer_emitted_ = true;
    out.push_back(e.out);
    queue_.pop_front();
  }
  counters_.postures_released += out.size();
  return out;
}

std::vector<ArbitratedPosture> RecognitionArbiter::flush() {
  std::vector<ArbitratedPosture> out;
  for (const Entry& e : queue_) {
    if (!e.complete)
      drop(e, DropReason::kStreamEnded);
    else if (const auto why = refused(e))
      drop(e, *why);
    else
      out.push_back(e.out);
  }
  queue_.clear();
  counters_.postures_released += out.size();
  return out;
}

}  // namespace sign_hand::core
