#include "sign_hand/pipeline/gesture_spotter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sign_hand/dynamic/dtw_distance.h"
#include "sign_hand/dynamic/gesture_feature.h"
#include "sign_hand/preprocess/static_gate.h"

namespace sign_hand::core {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("GestureSpotter: ") + what);
}

// Two windows overlap by more than `slack` seconds.
bool overlaps(const SpottedGesture& a, const SpottedGesture& b, double slack) {
  return std::min(a.last_stamp, b.last_stamp) - std::max(a.first_stamp, b.first_stamp) > slack;
}

}  // namespace

const char* gestureEndName(SpottedGesture::End end) {
  switch (end) {
    case SpottedGesture::End::kStop:
      return "stop";
    case SpottedGesture::End::kQuiet:
      return "quiet";
    case SpottedGesture::End::kRest:
      return "rest";
    case SpottedGesture::End::kTravel:
      return "travel";
    case SpottedGesture::End::kExhausted:
      return "exhausted";
    case SpottedGesture::End::kFlush:
      break;
  }
  return "flush";
}

GestureSpotter::GestureSpotter(std::shared_ptr<const DtwClassifier> model,
                               const GestureSpotterOptions& options)
    : model_(std::move(model)), options_(options), order_(options.order) {
  require(model_ && model_->trained(), "the DTW model is not trained");
  require(model_->featureName() == kGestureFeatureName &&
              model_->featureDimension() == kGestureFeatureDimension,
          ("the model's feature is '" + (model_ ? model_->featureName() : std::string()) +
           "', expected " + kGestureFeatureName)
              .c_str());
  const auto& o = options_;
  require(o.moving_speed >= 0.0, "moving_speed < 0");
  require(o.min_moving_fraction >= 0.0 && o.min_moving_fraction <= 1.0,
          "min_moving_fraction outside 0..1");
  require(o.sample_period_s > 0.0, "sample_period_s <= 0");
  require(o.min_duration_s >= 2.0 * o.sample_period_s, "min_duration_s shorter than two samples");
  require(o.max_duration_s >= o.min_duration_s, "max_duration_s < min_duration_s");
  require(o.duration_step_s > 0.0, "duration_step_s <= 0");
  require(o.evaluate_period_s >= 0.0, "evaluate_period_s < 0");
  require(o.confirm_after_s >= 0.0, "confirm_after_s < 0");
  require(o.end_settle_s >= 0.0, "end_settle_s < 0");
  require(o.end_still_s >= 0.0, "end_still_s < 0");
  require(o.end_palm_travel_m >= 0.0, "end_palm_travel_m < 0");
  require(o.end_palm_travel_away_m >= 0.0, "end_palm_travel_away_m < 0");
  require(o.max_gap_s > 0.0, "max_gap_s <= 0");
  require(o.end_stop_speed >= 0.0 && o.end_stop_s >= 0.0 && o.end_stop_lead_s >= 0.0,
          "end_stop_speed, end_stop_s or end_stop_lead_s < 0");
  require(o.end_onset_speed >= 0.0 && o.end_onset_s >= 0.0, "end_onset_speed or end_onset_s < 0");
  require(o.end_stop_confirm_s >= 0.0 && o.end_stop_reach_s >= 0.0,
          "end_stop_confirm_s or end_stop_reach_s < 0");
  const int max_samples =
      static_cast<int>(std::floor(o.max_duration_s / o.sample_period_s + 1e-9)) + 1;
  window_entries_.reserve(max_samples);
  raw_.features = TimeSeries(0, kGestureFeatureDimension);
  raw_.features.data.reserve(static_cast<std::size_t>(max_samples) * kGestureFeatureDimension);
  raw_.defects.reserve(max_samples);
  // The templates as matched, padded for the DTW distance code (dtw_distance.h).
  class_templates_.resize(static_cast<std::size_t>(model_->classCount()));
  for (int t = 0; t < model_->templateCount(); ++t) {
    const TimeSeries series = model_->templateSeries(t);
    PaddedTemplate p;
    p.length = series.length();
    padFrames(series.data.data(), series.length(), series.dims, &p.frames);
    class_templates_[static_cast<std::size_t>(model_->templateLabel(t))].push_back(std::move(p));
  }
}

void GestureSpotter::clearStops() {
  slow_since_ = std::numeric_limits<double>::infinity();
  stop_start_ = stop_last_ = onset_stop_ = -1e300;
}

void GestureSpotter::trackStops(const Entry& e) {
  const auto& o = options_;
  if (!e.usable || e.speed >= o.end_stop_speed)
    slow_since_ = std::numeric_limits<double>::infinity();
  else if (!std::isfinite(slow_since_))
    slow_since_ = e.stamp;
  if (std::isfinite(slow_since_) && e.stamp - slow_since_ >= o.end_stop_s) {
    stop_start_ = slow_since_;
    stop_last_ = e.stamp;
  } else if (e.usable && e.stamp - stop_last_ <= o.end_onset_s && e.speed >= o.end_onset_speed) {
    onset_stop_ = stop_last_;  // a brisk start right after the stop: a new movement
  }
}

bool GestureSpotter::pendingEndedByStop() const {
  // The latest stop, and a brisk start after it (a later stop without one: the movement after
  // the first stop was no new movement, but the gesture going on).
  return pending_ && pending_complete_ && onset_stop_ == stop_last_ &&
         onset_stop_ >= pending_->last_stamp - options_.end_stop_lead_s;
}

double GestureSpotter::wholeOverPrefix(const TimeSeries& window, int label) {
  // A window that ends at a pause or a reversal inside a gesture (the turn of a wrist roll)
  // can still be within its class's threshold; matched open-ended, it fits a start of the
  // templates better than all of them.
  // Costs scaled as the classifier's (the total over the two lengths).
  const TimeSeries q = model_->prepare(window);
  const int m = q.length();
  padFrames(q.data.data(), m, q.dims, &dp_query_);
  const int stride = paddedStride(q.dims);
  double whole = std::numeric_limits<double>::infinity();
  double prefix = std::numeric_limits<double>::infinity();
  for (const PaddedTemplate& t : class_templates_[static_cast<std::size_t>(label)]) {
    dtwOpenEndTotals(dp_query_.data(), m, t.frames.data(), t.length, stride, &dp_rows_, &dp_cost_);
    whole = std::min(whole, dp_cost_.back() / static_cast<double>(m + t.length));
    for (int j = 1; j < t.length; ++j)
      prefix = std::min(prefix, dp_cost_[j - 1] / static_cast<double>(m + j));
  }
  return whole > 0.0 ? prefix / whole : std::numeric_limits<double>::infinity();
}

double gestureReturnRatio(const TimeSeries& window) {
  // How far the window's last frame lies from its first, over the farthest any frame of it gets
  // from the first: near 0 for a movement that comes back to where it began, 1 for one that
  // ends at its farthest point (the turn of a wrist roll, the held shape of a shape change).
  const int n = window.length();
  if (n < 2) return 0.0;
  const double* first = window.frame(0);
  auto distance = [&](int t) {
    const double* f = window.frame(t);
    double sum = 0.0;
    for (int d = 0; d < window.dims; ++d) sum += (f[d] - first[d]) * (f[d] - first[d]);
    return std::sqrt(sum);
  };
  double farthest = 0.0;
  for (int t = 1; t < n; ++t) farthest = std::max(farthest, distance(t));
  return farthest > 0.0 ? distance(n - 1) / farthest : 0.0;
}

void GestureSpotter::reset() {
  history_.clear();
  order_.reset();
  last_evaluation_ = -1e300;
  reported_until_ = -1e300;
  reported_label_ = -1;
  pending_.reset();
  matching_from_ = std::numeric_limits<double>::infinity();
  still_since_ = std::numeric_limits<double>::infinity();
  clearStops();
}

std::optional<SpottedGesture> GestureSpotter::process(const HandFrame& frame) {
  return process(frame, order_.check(frame));
}

std::optional<SpottedGesture> GestureSpotter::process(const HandFrame& frame, StreamVerdict order) {
  ++counters_.frames;
  std::optional<SpottedGesture> flushed;
  switch (order) {
    case StreamVerdict::kInOrder:
      break;
    case StreamVerdict::kOutOfOrder:
      counters_.defects.add(FrameDefect::kTimeBackwards);
      return std::nullopt;
    case StreamVerdict::kDiscontinuity:
      // A new stream (a replay restarted, the clock stepped): what came before cannot form a
      // gesture with what follows. A pending candidate was complete, so it is still worth
      // reporting; this frame then starts the new history.
      ++counters_.discontinuities;
      flushed = flush();
      history_.clear();
      last_evaluation_ = -1e300;
      reported_until_ = -1e300;
      reported_label_ = -1;
      matching_from_ = std::numeric_limits<double>::infinity();
      clearStops();
      break;
  }
  Entry e;
  e.frame_id = frame.frame_id;
  e.stamp = frame.stamp;
  const FrameDefect defect = validateFrame(frame, options_.validation);
  if (defect != FrameDefect::kNone) {
    counters_.defects.add(defect);
  } else {
    e.usable = true;
    gestureFeature(frame, e.feature.data());
    e.speed = StaticGate::maxSpeed(frame);
    e.moving = e.speed >= options_.moving_speed;
    e.palm = frame.palm_position;
    if (e.moving) ++counters_.moving;
  }
  if (!e.usable || e.moving)
    still_since_ = std::numeric_limits<double>::infinity();
  else if (!std::isfinite(still_since_))
    still_since_ = e.stamp;
  trackStops(e);
  // The oldest window needs max_duration_s plus the gap tolerance of its first instant.
  while (!history_.empty() &&
         history_.front().stamp < e.stamp - options_.max_duration_s - options_.max_gap_s)
    history_.pop_front();
  history_.push_back(e);

  if (e.stamp - last_evaluation_ >= options_.evaluate_period_s) {
    last_evaluation_ = e.stamp;
    evaluate(history_.back());
  }
  if (flushed) return flushed;
  return confirm(history_.back());
}

std::optional<SpottedGesture> GestureSpotter::flush() {
  if (!pending_) return std::nullopt;
  ++counters_.pending_at_end;
  SpottedGesture out = *pending_;
  out.end = SpottedGesture::End::kFlush;
  pending_.reset();
  if (!history_.empty()) {
    out.reported_frame_id = history_.back().frame_id;
    out.reported_stamp = history_.back().stamp;
  }
  reported_until_ = out.last_stamp;
  reported_label_ = out.label_index;
  reported_score_ = out.score;
  ++counters_.gestures;
  return out;
}

void GestureSpotter::evaluate(const Entry& newest) {
  ++counters_.evaluations;
  matching_from_ = std::numeric_limits<double>::infinity();
  const double span = newest.stamp - history_.front().stamp;
  for (double d = options_.min_duration_s; d <= options_.max_duration_s + 1e-9;
       d += options_.duration_step_s) {
    if (d > span + options_.max_gap_s) break;  // not enough history yet
    if (!buildWindow(newest.stamp, d)) continue;
    std::optional<SpottedGesture> c = classifyWindow();
    if (!c) continue;
    ++counters_.candidates;
    // Windows reaching back into a reported gesture would report it (or its tail) again.
    if (c->first_stamp < reported_until_ - options_.refractory_overlap_s) continue;
    // The same gesture again straight after its report: its tail, unless it fits better (then
    // the report was the wrong part: a match of the transition into it, say).
    if (options_.repeat_gap_s >= 0.0 && c->label_index == reported_label_ &&
        c->first_stamp < reported_until_ + options_.repeat_gap_s && c->score >= reported_score_)
      continue;
    if (pending_ && !overlaps(*pending_, *c, 0.0)) {
      // A separate gesture while another waits: the waiting one is complete (c lies after it).
      continue;  // confirm() reports pending_ first; c is found again at the next evaluation
    }
    // The pending gesture ended where the motion stopped: windows reaching on past the stop
    // take in the next movement (with 1 s smoothing blocks, often still within the threshold).
    if (pendingEndedByStop() && stop_start_ >= pending_->last_stamp - options_.end_stop_lead_s &&
        c->last_stamp > stop_start_ + options_.end_stop_reach_s)
      continue;
    if (!pending_ || c->score < pending_->score) {
      pending_ = *c;
      pending_since_ = newest.stamp;
      pending_complete_ = options_.end_complete_ratio <= 0.0 ||
                          wholeOverPrefix(series_, c->label_index) >= options_.end_complete_ratio;
      if (!pending_complete_) ++counters_.partial_candidates;
      pending_return_ = gestureReturnRatio(series_);
    }
  }
}

bool GestureSpotter::buildWindow(double t_end, double duration) {
  ++counters_.windows;
  const double dt = options_.sample_period_s;
  const int n = static_cast<int>(std::floor(duration / dt + 1e-9)) + 1;
  const double t0 = t_end - (n - 1) * dt;
  window_entries_.clear();
  // History is in time order: walk it once, keeping for each instant the nearest frame.
  std::size_t i = 0;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * dt;
    while (i + 1 < history_.size() && history_[i + 1].stamp <= t) ++i;
    const Entry* best = &history_[i];
    if (i + 1 < history_.size() && std::abs(history_[i + 1].stamp - t) < std::abs(best->stamp - t))
      best = &history_[i + 1];
    window_entries_.push_back(std::abs(best->stamp - t) <= options_.max_gap_s ? best : nullptr);
  }
  raw_.features.data.clear();
  raw_.defects.clear();
  bool any = false;
  for (const Entry* e : window_entries_) {
    if (e && e->usable) {
      raw_.features.append(e->feature.data());
      raw_.defects.push_back(FrameDefect::kNone);
      any = true;
    } else {
      static const std::array<double, kGestureFeatureDimension> kZero{};
      raw_.features.append(kZero.data());
      raw_.defects.push_back(FrameDefect::kNotValid);  // no frame near the instant, or unusable
    }
  }
  return any;
}

std::optional<SpottedGesture> GestureSpotter::classifyWindow() {
  const auto& o = options_.preprocess;
  // The thesis 5.2 rules one by one (as preprocessGesture), keeping track of which resampled
  // instants survive, so the reported gesture can say which frames it spans.
  int first = 0, last = raw_.length() - 1;
  while (first <= last && !raw_.usable(first)) ++first;
  while (last >= first && !raw_.usable(last)) --last;
  GestureCheck c = dropInvalidEnds(&raw_);
  if (c.ok()) c = interpolateInvalidRuns(&raw_, o.max_interior_invalid_run);
  if (!c.ok()) {
    ++counters_.windows_dropped;
    return std::nullopt;
  }
  series_ = raw_.features;  // copy into reused capacity
  int trimmed_front = 0, trimmed_back = 0;
  c = trimMotionless(&series_, o.trim, &trimmed_front, &trimmed_back);
  if (c.ok()) c = checkMinLength(series_, o.min_length);
  if (c.ok() && o.check_hand_up) c = checkHandUp(series_, o.hand_up);
  if (!c.ok()) {
    ++counters_.windows_dropped;
    return std::nullopt;
  }
  first += trimmed_front;
  last -= trimmed_back;
  // Velocity routing: a window of mostly still frames belongs to the static side.
  int usable = 0, moving = 0;
  for (int k = first; k <= last; ++k) {
    const Entry* e = window_entries_[k];
    if (!e || !e->usable) continue;
    ++usable;
    if (e->moving) ++moving;
  }
  if (usable == 0 || moving < options_.min_moving_fraction * usable) {
    ++counters_.windows_still;
    return std::nullopt;
  }
  ++counters_.windows_classified;
  if (const Entry* start = window_entries_[first])
    matching_from_ = std::min(matching_from_, start->stamp);
  const DtwPrediction p = model_->predict(series_, &workspace_);
  // The nearest real frames to the first and last kept instants.
  const Entry* a = nullptr;
  const Entry* b = nullptr;
  for (int k = first; k <= last && !a; ++k) a = window_entries_[k];
  for (int k = last; k >= first && !b; --k) b = window_entries_[k];
  if (observer_ && a && b) observer_({a->frame_id, b->frame_id, a->stamp, b->stamp, &series_, &p});
  if (p.rejected || p.label < 0) {
    ++counters_.windows_rejected;
    return std::nullopt;
  }
  if (!a || !b) return std::nullopt;
  SpottedGesture g;
  g.label_index = p.label;
  g.label = model_->classNames()[p.label];
  g.distance = p.distance;
  g.threshold = p.threshold;
  g.confidence = p.confidence;
  g.score = p.threshold > 0.0 ? p.distance / p.threshold : 0.0;
  g.first_frame_id = a->frame_id;
  g.first_stamp = a->stamp;
  g.last_frame_id = b->frame_id;
  g.last_stamp = b->stamp;
  return g;
}

double GestureSpotter::pendingPalmTravel() const {
  // The palm's largest distance, after the candidate's end, from where it was at the end.
  const Entry* end = nullptr;
  double travel = 0.0;
  for (auto it = history_.rbegin(); it != history_.rend() && it->stamp >= pending_->last_stamp;
       ++it)
    if (it->usable) end = &*it;
  if (!end) return 0.0;
  for (auto it = history_.rbegin(); it != history_.rend() && it->stamp > end->stamp; ++it)
    if (it->usable) travel = std::max(travel, (it->palm - end->palm).norm());
  return travel;
}

std::optional<SpottedGesture> GestureSpotter::confirm(const Entry& newest) {
  if (!pending_) return std::nullopt;
  // Streaming: the candidate is reported as soon as it can no longer improve. Every window
  // ending at an evaluation instant has been tried, so a better match of this gesture can only
  // come from windows ending later; once the candidate has stayed unbeaten for
  // confirm_after_s and its end lies end_settle_s in the past, those windows only add what
  // came after the gesture (a still hand, trimmed away: the same match; the next movement:
  // a worse one).
  // The motion stopped where the match ends and a new movement began: the gesture is over.
  const bool stopped = pendingEndedByStop();
  if (stopped) {
    if (newest.stamp - pending_since_ < options_.end_stop_confirm_s) return std::nullopt;
    return report(newest, SpottedGesture::End::kStop);
  }
  // A whole gesture that came back to where it began, and a stop of end_quiet_stop_s that began
  // after its end (within end_stop_lead_s): over, however slowly the hand then moves on (a short
  // transition to a nearby posture picks up slowly, like the rest of a roll after its turn; but
  // a match ending at a turn ends far from its start).
  if (options_.end_quiet_stop_s > 0.0 && pending_complete_ &&
      pending_return_ <= options_.end_quiet_return_ratio &&
      stop_start_ >= pending_->last_stamp - options_.end_stop_lead_s &&
      stop_last_ - stop_start_ >= options_.end_quiet_stop_s &&
      newest.stamp - pending_since_ >= options_.end_stop_confirm_s)
    return report(newest, SpottedGesture::End::kQuiet);
  if (newest.stamp - pending_since_ < options_.confirm_after_s) return std::nullopt;
  if (newest.stamp - pending_->last_stamp < options_.end_settle_s) return std::nullopt;
  // ... and the gesture is over: the hand has come to rest, or has gone elsewhere (the palm
  // travels; a rolling or re-shaping hand keeps its palm in place), or every window starting
  // with the candidate has been tried. A good match of the first part of a rotation gesture
  // is otherwise reported while the wrist is still rolling, and the rest reported again.
  // A rest ends only a whole gesture: the shape-change gestures hold their shape still for
  // ~0.8 s halfway through (5 -> 4, held, -> 5), and a match of their first half was reported
  // there, the rest then a second time.
  const bool rested = pending_complete_ && still_since_ <= newest.stamp - options_.end_still_s;
  // The palm also travels a little as the wrist rolls (its centre lies off the roll's axis): a
  // partial match ending far from where it began (at the turn of a roll) needs the palm to go
  // farther, as it does in a transition to the next sign. A partial match that comes back
  // (gestureReturnRatio small) ends as before: the complete-ratio check errs on whole gestures
  // too, and those would otherwise wait for the longest window.
  const bool ends_away = !pending_complete_ && options_.end_travel_return_ratio > 0.0 &&
                         pending_return_ > options_.end_travel_return_ratio;
  const bool moved_on = pendingPalmTravel() >=
                        (ends_away ? options_.end_palm_travel_away_m : options_.end_palm_travel_m);
  const bool exhausted = newest.stamp - pending_->first_stamp >= options_.max_duration_s;
  if (!rested && !moved_on && !exhausted) return std::nullopt;
  return report(newest, rested     ? SpottedGesture::End::kRest
                        : moved_on ? SpottedGesture::End::kTravel
                                   : SpottedGesture::End::kExhausted);
}

SpottedGesture GestureSpotter::report(const Entry& newest, SpottedGesture::End end) {
  SpottedGesture out = *pending_;
  out.end = end;
  pending_.reset();
  out.reported_frame_id = newest.frame_id;
  out.reported_stamp = newest.stamp;
  reported_until_ = out.last_stamp;
  reported_label_ = out.label_index;
  reported_score_ = out.score;
  ++counters_.gestures;
  if (end == SpottedGesture::End::kStop) ++counters_.ended_by_stop;
  return out;
}

}  // namespace sign_hand::core
