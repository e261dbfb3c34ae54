#include "sign_hand/record/gesture_capture.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "session_names.h"

namespace sign_hand::core {

void checkGestureCaptureConfig(const GestureCaptureConfig& c) {
  detail::checkName("subject", c.subject);
  detail::checkNames("gestures", c.gestures);
  if (c.samples_per_gesture < 1) throw std::invalid_argument("samples_per_gesture: must be >= 1");
  if (c.frames_per_sample < 2) throw std::invalid_argument("frames_per_sample: must be >= 2");
  if (!(c.frame_interval_s > 0.0)) throw std::invalid_argument("frame_interval_s: must be > 0 s");
  detail::checkFraction("max_invalid_fraction", c.max_invalid_fraction);
  detail::checkFraction("max_trim_fraction", c.preprocess.trim.max_trim_fraction);
  if (c.preprocess.max_interior_invalid_run < 0)
    throw std::invalid_argument("max_interior_invalid_run: must be >= 0");
  if (c.progress_every < 1) throw std::invalid_argument("progress_every: must be >= 1");
}

GestureCapture::GestureCapture(GestureCaptureConfig config, const RecordedCounts& already)
    : config_(std::move(config)) {
  checkGestureCaptureConfig(config_);
  for (const std::string& g : config_.gestures) {
    const RecordedGroup& group = already.group(g, kGesturePosition);
    const int have = static_cast<int>(group.samples.size());
    total_items_ += static_cast<std::size_t>(config_.samples_per_gesture);
    const int missing = config_.samples_per_gesture - have;
    done_before_ += static_cast<std::size_t>(config_.samples_per_gesture - std::max(missing, 0));
    int sample = group.nextSample();
    for (int k = 0; k < missing; ++k) plan_.push_back({g, sample++, have + k + 1});
  }
}

std::string GestureCapture::where() const {
  const GestureItem& it = plan_[next_];
  return "[" + std::to_string(done_before_ + next_ + 1) + "/" + std::to_string(total_items_) +
         "] '" + it.label + "' sample " + std::to_string(it.number) + "/" +
         std::to_string(config_.samples_per_gesture);
}

RecordEvent GestureCapture::prompt() const {
  char how[160];
  std::snprintf(how, sizeof how,
                "publish ~start, then perform it: %d frames, one every %.2f s (%.1f s)",
                config_.frames_per_sample, config_.frame_interval_s,
                (config_.frames_per_sample - 1) * config_.frame_interval_s);
  return {
      RecordEventKind::kPrompt, where() + ": perform '" + plan_[next_].label + "'; " + how, {}, {}};
}

RecordEvents GestureCapture::begin() {
  RecordEvents out;
  if (done_before_ > 0)
    out.push_back({RecordEventKind::kInfo,
                   "resuming subject '" + config_.subject + "': " + std::to_string(done_before_) +
                       " of " + std::to_string(total_items_) + " samples already in the file",
                   {},
                   {}});
  if (finished())
    out.push_back({RecordEventKind::kFinished,
                   "subject '" + config_.subject + "': all " + std::to_string(total_items_) +
                       " samples are recorded",
                   {},
                   {}});
  else
    out.push_back(prompt());
  return out;
}

RecordEvents GestureCapture::onStart() {
  RecordEvents out;
  if (finished()) return out;
  if (capturing_) {
    out.push_back(
        {RecordEventKind::kInfo, "start ignored: " + where() + " is already recording", {}, {}});
    return out;
  }
  start_requested_ = true;
  return out;
}

RecordEvents GestureCapture::onStop() {
  RecordEvents out;
  if (!capturing_) {
    start_requested_ = false;
    return out;
  }
  out.push_back({RecordEventKind::kCancelled,
                 where() + ": stopped by the operator after " + std::to_string(frames_.size()) +
                     " of " + std::to_string(config_.frames_per_sample) +
                     " frames; discarded, asking again",
                 {},
                 {}});
  capturing_ = false;
  start_requested_ = false;
  frames_.clear();
  out.push_back(prompt());
  return out;
}

RecordEvents GestureCapture::onFrame(const HandFrame& frame) {
  RecordEvents out;
  if (finished()) return out;
  if (!capturing_) {
    if (!start_requested_) return out;
    capturing_ = true;
    start_requested_ = false;
    frames_.clear();
    next_due_ = frame.stamp;
    out.push_back({RecordEventKind::kStarted, where() + ": recording", {}, {}});
  }
  // One frame every interval: the first at or after each step. Half a microsecond of slack
  // keeps a stamp that lands exactly on the step (a bag's 1/120 s grid) from slipping a frame.
  if (frame.stamp + 5e-7 < next_due_) return out;
  while (next_due_ <= frame.stamp + 5e-7) next_due_ += config_.frame_interval_s;
  const GestureItem& it = plan_[next_];
  LabelledFrame lf;
  lf.frame = frame;
  lf.subject = config_.subject;
  lf.label = it.label;
  lf.position = kGesturePosition;
  lf.sample = it.sample;
  frames_.push_back(std::move(lf));
  const int n = static_cast<int>(frames_.size());
  if (n >= config_.frames_per_sample)
    finishCapture(out);
  else if (n % config_.progress_every == 0)
    out.push_back({RecordEventKind::kProgress,
                   "Perform '" + it.label + "' - " + std::to_string(n) + "/" +
                       std::to_string(config_.frames_per_sample) + " frames",
                   {},
                   {}});
  return out;
}

void GestureCapture::finishCapture(RecordEvents& out) {
  capturing_ = false;
  std::vector<HandFrame> hand;
  hand.reserve(frames_.size());
  for (const LabelledFrame& f : frames_) hand.push_back(f.frame);
  const RawGesture raw = rawGestureFromFrames(hand, config_.validation);
  DefectCounter defects;
  for (FrameDefect d : raw.defects)
    if (d != FrameDefect::kNone) defects.add(d);
  const double invalid_fraction =
      static_cast<double>(defects.total()) / static_cast<double>(raw.length());
  auto refuse = [&](const std::string& why) {
    ++refused_;
    out.push_back(
        {RecordEventKind::kRefused, where() + ": refused, " + why + "; asking again", {}, {}});
    frames_.clear();
    out.push_back(prompt());
  };
  if (invalid_fraction > config_.max_invalid_fraction) {
    refuse(std::to_string(defects.total()) + " of " + std::to_string(raw.length()) +
           " frames invalid (" + detail::percent(invalid_fraction) + ": " + defects.summary() +
           ") > " + detail::percent(config_.max_invalid_fraction) + " allowed");
    return;
  }
  TimeSeries series;
  const GestureCheck check = preprocessGesture(raw, config_.preprocess, &series);
  if (!check.ok()) {
    refuse(std::string("pre-processing: ") + gestureDropName(check.drop) + ": " + check.reason);
    return;
  }
  const GestureItem& it = plan_[next_];
  ++accepted_;
  RecordEvent ev{RecordEventKind::kAccepted,
                 where() + ": accepted, " + std::to_string(raw.length()) + " frames (" +
                     std::to_string(defects.total()) + " invalid), " +
                     std::to_string(series.length()) + " after pre-processing, sample " +
                     std::to_string(it.sample),
                 std::move(frames_),
                 {}};
  char note[256];
  std::snprintf(note, sizeof note,
                "dynamic subject=%s label=%s sample=%d frames=%zu invalid=%zu preprocessed=%d",
                config_.subject.c_str(), it.label.c_str(), it.sample, ev.sample.size(),
                static_cast<std::size_t>(defects.total()), series.length());
  ev.note = note;
  frames_.clear();
  out.push_back(std::move(ev));
  advance(out);
}

void GestureCapture::advance(RecordEvents& out) {
  ++next_;
  start_requested_ = false;
  if (finished()) {
    out.push_back({RecordEventKind::kFinished,
                   "subject '" + config_.subject + "': all " + std::to_string(total_items_) +
                       " samples are recorded (" + std::to_string(accepted_) + " this session, " +
                       std::to_string(refused_) + " refused and asked again)",
                   {},
                   {}});
    return;
  }
  out.push_back(prompt());
}

}  // namespace sign_hand::core
