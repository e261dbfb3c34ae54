#include "sign_hand/sim/session_simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/posture_library.h"

#include "sign_hand/sim/pose_interpolation.h"

namespace sign_hand::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

void checkRange(const char* name, double lo, double hi) {
  if (!(lo > 0.0) || !(hi >= lo))
    throw std::invalid_argument(std::string("session ") + name + ": need 0 < min <= max, got " +
                                std::to_string(lo) + ".." + std::to_string(hi));
}

}  // namespace

SessionSimulator::SessionSimulator(const HandModel& model, const SessionConfig& config)
    : robot_(config.mode != Mode::kRri ? nullptr
             : config.robot            ? config.robot
                                       : RobotPerformer::loadDefault()),
      model_(robot_ ? robot_->model() : model),
      config_(config),
      solver_(model_) {
  for (const auto& label : config_.sequence)  // throws if unknown
    if (config_.gestures.empty() || !(isGesture(label) || label == kIdleToken)) {
      postureSpec(config_.mode, label);
      if (robot_) robot_->command(label);
    }
  for (const auto& name : config_.gestures) gestureSpec(name);
  if (!(config_.gesture_share >= 0.0 && config_.idle_share >= 0.0 &&
        config_.gesture_share + config_.idle_share <= 1.0))
    throw std::invalid_argument("session gesture_share and idle_share: need >= 0 and a sum <= 1");
  checkRange("hold duration", config_.hold_min_s, config_.hold_max_s);
  checkRange("transition duration", config_.transition_min_s, config_.transition_max_s);
  if (config_.lead_in_s < 0.0 || config_.lead_out_s < 0.0)
    throw std::invalid_argument("session lead-in/lead-out must be >= 0");
  const SubjectParams subject = config_.subject
                                    ? *config_.subject
                                    : makeSubject(config_.mode, config_.subject_index, config_.seed,
                                                  model_.handLength(), config_.variation);
  rng_ = Rng::derive(config_.seed, "session:" + subject.id);
  gesture_style_ = makeGestureStyle(subject, config_.seed);  // its own stream: rng_ is untouched
  leap_ = std::make_unique<LeapSimulator>(model_, subject, config_.tracking, config_.seed,
                                          config_.start_stamp_s, config_.first_frame_id);
  leap_->beginRecording(0);
  last_target_ = restTarget();
  if (!config_.sequence.empty()) {
    // A finite session is planned whole, so its length is known before the first frame.
    while (sequence_pos_ < config_.sequence.size()) startNextSegment();
    startNextSegment();  // the lead-out
    std::int64_t total = 0;
    for (const auto& s : pending_) total += s.frames;
    planned_frames_ = total;
  }
  current_.frames = 0;  // forces the first next() to start a segment
}

int SessionSimulator::framesFor(double seconds) const {
  return std::max(1, static_cast<int>(std::lround(seconds * config_.tracking.fps)));
}

SessionSimulator::Target SessionSimulator::restTarget() {
  // Relaxed, slightly curled, low and far: where a hand comes from and goes to.
  Target t;
  for (int f = 1; f < core::kFingerCount; ++f)
    t.pose.fingers[f] = {0.0, 20 * kDeg, 25 * kDeg, 15 * kDeg};
  t.pose.fingers[0] = {20 * kDeg, 0.0, 10 * kDeg, 10 * kDeg};
  if (robot_) t.pose = robot_->hand().pose({0.8, 0.8, 0.8, 0.8, 0.8});  // tendons slack
  t.placement = facingPlacement(core::Vec3(0.0, std::cos(40 * kDeg), std::sin(40 * kDeg)), 0.45,
                                0.0, subject().side);
  return t;
}

SessionSimulator::Target SessionSimulator::holdTarget(const std::string& label) {
  const SubjectParams& s = subject();
  const PostureSpec& spec = postureSpec(config_.mode, label);
  Target t;
  if (robot_) {  // robot A moves to the pose table's command for the label
    const RobotCommand& command = robot_->command(label);
    t.pose = robot_->pose(command, s, &rng_);
    t.roll = robot_->wristRoll(command, s, &rng_);
  } else {
    t.pose = solver_.solve(spec, s, &rng_);
    t.roll = solver_.wristRoll(spec, s, &rng_);
  }
  // Anywhere in a cone about the device axis (uniform over its cross-section).
  const double theta = config_.workspace_half_angle_rad * std::sqrt(rng_.uniform());
  const double phi = rng_.uniform(0.0, 2.0 * M_PI);
  const core::Vec3 dir(std::sin(theta) * std::cos(phi), std::cos(theta),
                       std::sin(theta) * std::sin(phi));
  const double distance =
      s.placement.distance_m + rng_.uniform(-config_.distance_spread_m, config_.distance_spread_m);
  t.placement = facingPlacement(dir, distance, t.roll, s.side);
  const double tilt = s.placement.orientation_sd_rad;
  t.placement =
      perturbed(t.placement, core::Vec3::Zero(),
                core::Vec3(rng_.normal(0.0, tilt), rng_.normal(0.0, tilt), rng_.normal(0.0, tilt)));
  return t;
}

std::string SessionSimulator::nextLabel() {
  if (!config_.sequence.empty()) return config_.sequence[sequence_pos_++];
  const auto& labels = postureLabels(config_.mode);
  std::string label;
  do {
    label =
        labels[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(labels.size()) - 1))];
  } while (label == previous_label_ && labels.size() > 1);
  return label;
}

SessionSimulator::Segment& SessionSimulator::pushSegment(GroundTruthSpan::Kind kind,
                                                         const std::string& label,
                                                         const Target& from, const Target& to,
                                                         int frames) {
  Segment s;
  s.span.kind = kind;
  s.span.label = label;
  s.from_pose = from.pose;
  s.to_pose = to.pose;
  s.from_place = from.placement;
  s.to_place = to.placement;
  s.from_roll = from.roll;
  s.to_roll = to.roll;
  s.frames = frames;
  pending_.push_back(s);
  return pending_.back();
}

void SessionSimulator::startNextSegment() {
  using Kind = GroundTruthSpan::Kind;
  const bool more_postures = config_.sequence.empty() || sequence_pos_ < config_.sequence.size();
  if (more_postures && !config_.gestures.empty()) {
    startMixedSegment();
  } else if (more_postures) {
    const bool first = previous_label_.empty();
    const std::string label = nextLabel();
    const Target to = holdTarget(label);
    const int move = framesFor(rng_.uniform(config_.transition_min_s, config_.transition_max_s));
    const int lead_in = first ? framesFor(config_.lead_in_s) : 0;
    Segment& enter = pushSegment(Kind::kTransition, "", last_target_, to, move + lead_in);
    enter.hidden_first = static_cast<int>(0.4 * lead_in);
    pushSegment(Kind::kStatic, label, to, to,
                framesFor(rng_.uniform(config_.hold_min_s, config_.hold_max_s)));
    previous_label_ = label;
    last_target_ = to;
  } else if (!left_view_) {
    const Target rest = restTarget();
    Segment& leave =
        pushSegment(Kind::kTransition, "", last_target_, rest, framesFor(config_.lead_out_s));
    leave.hidden_last = leave.frames / 2;
    leave.ends_session = true;
    last_target_ = rest;
    left_view_ = true;
  } else {
    // Past the end: nobody in view, one-second spans so every span stays finite.
    Segment& away = pushSegment(Kind::kTransition, "", last_target_, last_target_, framesFor(1.0));
    away.hidden_first = away.frames;
  }
}

int SessionSimulator::enteringFrames() {
  const int lead_in = entered_ ? 0 : framesFor(config_.lead_in_s);
  entered_ = true;
  return lead_in;
}

HandPlacement SessionSimulator::randomPlacement(double half_angle_rad, double roll_rad) {
  const SubjectParams& s = subject();
  const double theta = half_angle_rad * std::sqrt(rng_.uniform());
  const double phi = rng_.uniform(0.0, 2.0 * M_PI);
  const core::Vec3 dir(std::sin(theta) * std::cos(phi), std::cos(theta),
                       std::sin(theta) * std::sin(phi));
  const double distance =
      s.placement.distance_m + rng_.uniform(-config_.distance_spread_m, config_.distance_spread_m);
  return facingPlacement(dir, distance, roll_rad, s.side);
}

void SessionSimulator::startMixedSegment() {
  std::string label;
  if (!config_.sequence.empty()) {
    label = config_.sequence[sequence_pos_++];
    if (label == kIdleToken) {
      pushIdle();
      return;
    }
  } else {
    const double u = rng_.uniform();
    if (u < config_.gesture_share) {
      label = config_.gestures[static_cast<std::size_t>(
          rng_.uniformInt(0, static_cast<int>(config_.gestures.size()) - 1))];
    } else if (u < config_.gesture_share + config_.idle_share) {
      pushIdle();
      return;
    } else {
      label = nextLabel();
    }
  }
  if (isGesture(label)) {
    pushGesture(label);
    return;
  }
  const Target to = holdTarget(label);
  const int move = framesFor(rng_.uniform(config_.transition_min_s, config_.transition_max_s));
  const int lead_in = enteringFrames();
  Segment& enter =
      pushSegment(GroundTruthSpan::Kind::kTransition, "", last_target_, to, move + lead_in);
  enter.hidden_first = static_cast<int>(0.4 * lead_in);
  pushSegment(GroundTruthSpan::Kind::kStatic, label, to, to,
              framesFor(rng_.uniform(config_.hold_min_s, config_.hold_max_s)));
  previous_label_ = label;
  last_target_ = to;
}

void SessionSimulator::pushGesture(const std::string& name) {
  using Kind = GroundTruthSpan::Kind;
  const auto performance = std::make_shared<const GesturePerformance>(
      gestureSpec(name), solver_, subject(), gesture_style_, rng_);
  // In front of the device with the fingers up (thesis 5.3): the inner half of the workspace.
  const HandPlacement base = randomPlacement(0.5 * config_.workspace_half_angle_rad, 0.0);
  auto target = [&](double t) {
    Target x;
    x.pose = performance->pose(t);
    x.roll = performance->roll(t);
    x.placement = rolledPlacement(base, x.roll, subject().side);
    return x;
  };
  const Target start = target(0.0), end = target(performance->duration());
  const int move = framesFor(rng_.uniform(config_.transition_min_s, config_.transition_max_s));
  const int lead_in = enteringFrames();
  Segment& enter = pushSegment(Kind::kTransition, "", last_target_, start, move + lead_in);
  enter.hidden_first = static_cast<int>(0.4 * lead_in);
  Segment& g = pushSegment(Kind::kDynamic, name, start, end, framesFor(performance->duration()));
  g.gesture = performance;
  g.gesture_base = base;
  previous_label_ = name;
  last_target_ = end;
}

void SessionSimulator::pushIdle() {
  using Kind = GroundTruthSpan::Kind;
  const int lead_in = enteringFrames();
  if (rng_.chance(0.5)) {
    // A pause: the hand drops to rest and stays there a while.
    const Target rest = restTarget();
    Segment& drop = pushSegment(
        Kind::kTransition, "", last_target_, rest,
        framesFor(rng_.uniform(config_.transition_min_s, config_.transition_max_s)) + lead_in);
    drop.hidden_first = static_cast<int>(0.4 * lead_in);
    pushSegment(Kind::kTransition, "", rest, rest, framesFor(rng_.uniform(1.0, 2.5)));
    last_target_ = rest;
  } else {
    // Movement that means nothing: the relaxed hand wanders across the workspace while the
    // fingers scratch.
    Target to = restTarget();
    to.roll = rng_.uniform(-0.4, 0.4);
    to.placement = randomPlacement(config_.workspace_half_angle_rad, to.roll);
    Segment& f = pushSegment(Kind::kTransition, "", last_target_, to,
                             framesFor(rng_.uniform(1.5, 3.0)) + lead_in);
    f.hidden_first = static_cast<int>(0.4 * lead_in);
    f.fidget_hz = rng_.uniform(2.0, 4.0);
    f.fidget_amplitude_rad = rng_.uniform(15.0, 35.0) * kDeg;
    last_target_ = to;
  }
}

core::HandFrame SessionSimulator::next() {
  span_started_ = false;
  if (frame_in_segment_ >= current_.frames) {
    if (pending_.empty()) startNextSegment();
    current_ = pending_.front();
    pending_.pop_front();
    frame_in_segment_ = 0;
    current_.span.first_frame_id = leap_->nextFrameId();
    current_.span.last_frame_id = current_.span.first_frame_id + current_.frames - 1;
    current_.span.first_stamp_s = leap_->nextStamp();
    span_ = current_.span;
    span_started_ = true;
    if (current_.hidden_first > 0) leap_->dropNext(current_.hidden_first);
  }
  const int k = frame_in_segment_++;
  if (current_.hidden_last > 0 && k == current_.frames - current_.hidden_last)
    leap_->dropNext(current_.hidden_last);
  if (current_.ends_session && k == current_.frames - 1) finished_ = true;
  const double s = current_.span.kind == GroundTruthSpan::Kind::kStatic
                       ? 1.0
                       : minimumJerk((k + 1.0) / static_cast<double>(current_.frames));
  HandPose pose = blendPoses(current_.from_pose, current_.to_pose, s);
  HandPlacement place = interpolate(current_.from_place, current_.to_place, s);
  double roll = (1.0 - s) * current_.from_roll + s * current_.to_roll;
  if (current_.gesture) {
    const double t = k / config_.tracking.fps;
    pose = current_.gesture->pose(t);
    roll = current_.gesture->roll(t);
    place = rolledPlacement(current_.gesture_base, roll, subject().side);
  } else if (current_.fidget_amplitude_rad > 0.0) {
    // Scratching: the four fingers flex and extend together, a few times a second.
    const double t = k / config_.tracking.fps;
    const double bend =
        current_.fidget_amplitude_rad * 0.5 * (1.0 - std::cos(2.0 * M_PI * current_.fidget_hz * t));
    for (int f = 1; f < core::kFingerCount; ++f) {
      pose.fingers[f][kBase] += 0.6 * bend;
      pose.fingers[f][kMid] += bend;
      pose.fingers[f][kEnd] += 0.6 * bend;
    }
  }
  return leap_->step(pose, place, roll);
}

void appendShuffledRounds(const std::vector<std::string>& items, int rounds, Rng& rng,
                          std::vector<std::string>* sequence) {
  for (int r = 0; r < rounds; ++r) {
    std::vector<std::string> round = items;
    for (std::size_t k = round.size(); k > 1; --k)
      std::swap(round[k - 1], round[rng.uniformInt(0, static_cast<int>(k) - 1)]);
    if (!round.empty() && !sequence->empty() && sequence->back() == round.front())
      std::swap(round.front(), round.back());
    sequence->insert(sequence->end(), round.begin(), round.end());
  }
}

}  // namespace sign_hand::sim
