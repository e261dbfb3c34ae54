#include "sign_hand/record/posture_session.h"

#include <cstdio>
#include <stdexcept>

#include "session_names.h"
#include "sign_hand/preprocess/static_gate.h"

namespace sign_hand::core {

const std::vector<std::string>& thesisPositions() {
  static const std::vector<std::string> kPositions = {"centre", "up", "down", "left", "right"};
  return kPositions;
}

void checkPostureSessionConfig(const PostureSessionConfig& c) {
  detail::checkName("subject", c.subject);
  detail::checkNames("labels", c.labels);
  if (!c.positions.empty()) detail::checkNames("positions", c.positions);
  if (c.frames_per_position < 1)
    throw std::invalid_argument("frames_per_position: " + std::to_string(c.frames_per_position) +
                                " < 1");
  if (!(c.prepare_s >= 0.0)) throw std::invalid_argument("prepare_s: must be >= 0");
  detail::checkFraction("max_unusable_fraction", c.max_unusable_fraction);
  if (!(c.max_speed > 0.0)) throw std::invalid_argument("max_speed: must be > 0 m/s");
  if (c.progress_every < 1) throw std::invalid_argument("progress_every: must be >= 1");
}

PostureSession::PostureSession(PostureSessionConfig config, const RecordedCounts& already)
    : config_(std::move(config)) {
  if (config_.positions.empty()) config_.positions = thesisPositions();
  checkPostureSessionConfig(config_);
  // The thesis' order: a posture at all positions, then the next posture.
  for (const std::string& label : config_.labels) {
    for (const std::string& position : config_.positions) {
      ++total_items_;
      const RecordedGroup& g = already.group(label, position);
      if (g.frames >= config_.frames_per_position) {
        ++done_before_;
        continue;
      }
      plan_.push_back(
          {label, position, config_.frames_per_position - g.frames, g.nextSample(), g.frames});
    }
  }
}

std::string PostureSession::where() const {
  const PostureItem& it = plan_[next_];
  return "[" + std::to_string(done_before_ + next_ + 1) + "/" + std::to_string(total_items_) +
         "] '" + it.label + "' at '" + it.position + "'";
}

RecordEvent PostureSession::prompt() const {
  const PostureItem& it = plan_[next_];
  char when[96];
  if (config_.operator_start)
    std::snprintf(when, sizeof when, "publish ~start when ready");
  else
    std::snprintf(when, sizeof when, "recording starts %.1f s from now, once the hand is seen",
                  config_.prepare_s);
  std::string text = where() + ": sign '" + it.label + "' at position '" + it.position + "', " +
                     std::to_string(it.frames) + " frames; " + when;
  if (it.already > 0) text += " (" + std::to_string(it.already) + " frames already in the file)";
  return {RecordEventKind::kPrompt, text, {}, {}};
}

RecordEvents PostureSession::begin() {
  RecordEvents out;
  if (done_before_ > 0)
    out.push_back({RecordEventKind::kInfo,
                   "resuming subject '" + config_.subject + "': " + std::to_string(done_before_) +
                       " of " + std::to_string(total_items_) + " blocks already in the file",
                   {},
                   {}});
  state_ = State::kWaiting;
  if (finished()) {
    state_ = State::kFinished;
    out.push_back({RecordEventKind::kFinished,
                   "subject '" + config_.subject + "': all " + std::to_string(total_items_) +
                       " blocks are recorded",
                   {},
                   {}});
  } else {
    out.push_back(prompt());
  }
  return out;
}

RecordEvents PostureSession::onStart() {
  RecordEvents out;
  if (state_ == State::kWaiting && config_.operator_start) {
    start_requested_ = true;
  } else if (state_ == State::kCapturing) {
    out.push_back(
        {RecordEventKind::kInfo, "start ignored: " + where() + " is already recording", {}, {}});
  } else if (state_ == State::kWaiting) {
    out.push_back({RecordEventKind::kInfo,
                   "start ignored: recording starts by itself (operator_start is off)",
                   {},
                   {}});
  }
  return out;
}

RecordEvents PostureSession::onStop() {
  RecordEvents out;
  if (state_ != State::kCapturing) return out;
  out.push_back({RecordEventKind::kCancelled,
                 where() + ": stopped by the operator after " + std::to_string(block_.size()) +
                     " of " + std::to_string(plan_[next_].frames) +
                     " frames; discarded, asking again",
                 {},
                 {}});
  state_ = State::kWaiting;
  have_prompt_stamp_ = false;
  start_requested_ = false;
  out.push_back(prompt());
  return out;
}

void PostureSession::startCapture(RecordEvents& out) {
  state_ = State::kCapturing;
  block_.clear();
  block_.reserve(static_cast<std::size_t>(plan_[next_].frames));
  defects_ = DefectCounter();
  moving_ = 0;
  order_.reset();
  out.push_back({RecordEventKind::kStarted, where() + ": recording, hold still", {}, {}});
}

RecordEvents PostureSession::onFrame(const HandFrame& frame) {
  RecordEvents out;
  if (state_ == State::kFinished) return out;
  if (state_ == State::kWaiting) {
    if (!have_prompt_stamp_) {
      have_prompt_stamp_ = true;
      prompt_stamp_ = frame.stamp;
    }
    bool go = false;
    if (config_.operator_start)
      go = start_requested_;
    else
      go = frame.stamp - prompt_stamp_ >= config_.prepare_s &&
           validateFrame(frame, config_.validation) == FrameDefect::kNone;
    if (!go) return out;
    startCapture(out);
  }
  // Capturing: keep every frame, count what the training pipeline would drop.
  const PostureItem& it = plan_[next_];
  LabelledFrame lf;
  lf.frame = frame;
  lf.subject = config_.subject;
  lf.label = it.label;
  lf.position = it.position;
  lf.sample = it.sample;
  block_.push_back(std::move(lf));
  const FrameDefect defect = validateFrame(frame, config_.validation);
  if (defect != FrameDefect::kNone) {
    defects_.add(defect);
  } else if (!order_.accept(frame)) {
    defects_.add(FrameDefect::kTimeBackwards);
  } else if (!StaticGate{config_.max_speed}.isStill(frame)) {
    ++moving_;
  }
  const int n = static_cast<int>(block_.size());
  if (n >= it.frames) {
    finishCapture(out);
  } else if (n % config_.progress_every == 0) {
    out.push_back({RecordEventKind::kProgress,
                   "Sign '" + it.label + "' at position '" + it.position + "' - hold still; " +
                       std::to_string(n) + "/" + std::to_string(it.frames) + " frames",
                   {},
                   {}});
  }
  return out;
}

void PostureSession::finishCapture(RecordEvents& out) {
  const PostureItem& it = plan_[next_];
  const std::size_t unusable = defects_.total() + moving_;
  const double fraction = static_cast<double>(unusable) / static_cast<double>(block_.size());
  std::string reasons =
      defects_.total() > 0 ? defects_.summary() : std::string();  // summary() says "none"
  if (moving_ > 0)
    reasons += std::string(reasons.empty() ? "" : " ") + "moving=" + std::to_string(moving_);
  const std::string counts = std::to_string(unusable) + " of " + std::to_string(block_.size()) +
                             " frames unusable (" + detail::percent(fraction) +
                             (reasons.empty() ? "" : ": " + reasons) + ")";
  if (fraction > config_.max_unusable_fraction) {
    ++refused_;
    out.push_back({RecordEventKind::kRefused,
                   where() + ": refused, " + counts + " > " +
                       detail::percent(config_.max_unusable_fraction) + " allowed; asking again",
                   {},
                   {}});
    state_ = State::kWaiting;
    have_prompt_stamp_ = false;
    start_requested_ = false;
    out.push_back(prompt());
    return;
  }
  ++accepted_;
  RecordEvent ev{RecordEventKind::kAccepted,
                 where() + ": accepted, " + counts + ", sample " + std::to_string(it.sample),
                 std::move(block_),
                 {}};
  char note[256];
  std::snprintf(note, sizeof note,
                "static subject=%s label=%s position=%s sample=%d frames=%zu unusable=%zu",
                config_.subject.c_str(), it.label.c_str(), it.position.c_str(), it.sample,
                ev.sample.size(), unusable);
  ev.note = note;
  block_.clear();
  out.push_back(std::move(ev));
  advance(out);
}

void PostureSession::advance(RecordEvents& out) {
  ++next_;
  have_prompt_stamp_ = false;
  start_requested_ = false;
  if (finished()) {
    state_ = State::kFinished;
    out.push_back({RecordEventKind::kFinished,
                   "subject '" + config_.subject + "': all " + std::to_string(total_items_) +
                       " blocks are recorded (" + std::to_string(accepted_) + " this session, " +
                       std::to_string(refused_) + " refused and asked again)",
                   {},
                   {}});
    return;
  }
  state_ = State::kWaiting;
  out.push_back(prompt());
}

}  // namespace sign_hand::core
