#include "sign_hand/preprocess/frame_validation.h"

#include <cmath>

namespace sign_hand::core {
namespace {

constexpr double kMinUnitNorm = 0.5;  // a "unit" vector shorter than this is broken data
constexpr double kMaxUnitNorm = 1.5;  // ... or longer than this (1e30 is finite but absurd)

bool finite(const Vec3& v) { return v.allFinite(); }

bool inBox(const Vec3& v, const ValidationOptions& o) {
  return (v.array() >= o.range_min.array()).all() && (v.array() <= o.range_max.array()).all();
}

}  // namespace

const char* frameDefectName(FrameDefect d) {
  switch (d) {
    case FrameDefect::kNone:
      return "none";
    case FrameDefect::kNotValid:
      return "not_valid";
    case FrameDefect::kNonFinite:
      return "non_finite";
    case FrameDefect::kZeroVector:
      return "zero_vector";
    case FrameDefect::kMissingFinger:
      return "missing_finger";
    case FrameDefect::kMultipleHands:
      return "multiple_hands";
    case FrameDefect::kTimeBackwards:
      return "time_backwards";
    case FrameDefect::kOutOfRange:
      return "out_of_range";
    case FrameDefect::kImplausibleHand:
      return "implausible_hand";
    case FrameDefect::kTooFast:
      return "too_fast";
    default:
      return "unknown";
  }
}

FrameDefect validateFrame(const HandFrame& f, const ValidationOptions& options,
                          std::string* field) {
  auto fail = [field](FrameDefect d, const std::string& name) {
    if (field) *field = name;
    return d;
  };
  if (!f.valid) return fail(FrameDefect::kNotValid, "valid");
  if (!std::isfinite(f.stamp)) return fail(FrameDefect::kNonFinite, "stamp");
  if (options.reject_multiple_hands && f.hands_in_view > 1)
    return fail(FrameDefect::kMultipleHands, "hands_in_view");
  if (!finite(f.palm_position)) return fail(FrameDefect::kNonFinite, "palm_position");
  if (!finite(f.palm_velocity)) return fail(FrameDefect::kNonFinite, "palm_velocity");
  if (!finite(f.palm_normal)) return fail(FrameDefect::kNonFinite, "palm_normal");
  if (!finite(f.hand_direction)) return fail(FrameDefect::kNonFinite, "hand_direction");
  if (f.palm_normal.norm() < kMinUnitNorm) return fail(FrameDefect::kZeroVector, "palm_normal");
  if (f.hand_direction.norm() < kMinUnitNorm)
    return fail(FrameDefect::kZeroVector, "hand_direction");
  for (int i = 0; i < kFingerCount; ++i) {
    const Finger& fi = f.fingers[i];
    const std::string n = fingerName(i);
    if (!finite(fi.tip_position)) return fail(FrameDefect::kNonFinite, n + ".tip_position");
    if (!finite(fi.tip_velocity)) return fail(FrameDefect::kNonFinite, n + ".tip_velocity");
    if (!finite(fi.direction)) return fail(FrameDefect::kNonFinite, n + ".direction");
    bool all_zero = fi.tip_position.isZero(0.0);
    for (const Vec3& j : fi.joints) {
      if (!finite(j)) return fail(FrameDefect::kNonFinite, n + ".joints");
      all_zero = all_zero && j.isZero(0.0);
    }
    if (all_zero) return fail(FrameDefect::kMissingFinger, n);
    if (fi.direction.norm() < kMinUnitNorm) return fail(FrameDefect::kZeroVector, n + ".direction");
  }
  // Plausibility, after every value is known to be finite.
  if (f.palm_normal.norm() > kMaxUnitNorm) return fail(FrameDefect::kOutOfRange, "palm_normal");
  if (f.hand_direction.norm() > kMaxUnitNorm)
    return fail(FrameDefect::kOutOfRange, "hand_direction");
  if (!inBox(f.palm_position, options)) return fail(FrameDefect::kOutOfRange, "palm_position");
  const double max_speed2 = options.max_speed * options.max_speed;
  if (f.palm_velocity.squaredNorm() > max_speed2)
    return fail(FrameDefect::kTooFast, "palm_velocity");
  for (int i = 0; i < kFingerCount; ++i) {
    const Finger& fi = f.fingers[i];
    const std::string n = fingerName(i);
    if (!inBox(fi.tip_position, options))
      return fail(FrameDefect::kOutOfRange, n + ".tip_position");
    if (fi.direction.norm() > kMaxUnitNorm) return fail(FrameDefect::kOutOfRange, n + ".direction");
    for (int j = 0; j < kJointCount; ++j)
      if (!inBox(fi.joints[j], options)) return fail(FrameDefect::kOutOfRange, n + ".joints");
    for (int j = 0; j + 1 < kJointCount; ++j)
      if ((fi.joints[j + 1] - fi.joints[j]).norm() > options.max_bone_length)
        return fail(FrameDefect::kImplausibleHand, n + ".bone" + std::to_string(j));
    if (fi.tip_velocity.squaredNorm() > max_speed2)
      return fail(FrameDefect::kTooFast, n + ".tip_velocity");
  }
  const double palm_width = (f.fingers[1].joints[kMcp] - f.fingers[4].joints[kMcp]).norm();
  if (palm_width < options.min_palm_width || palm_width > options.max_palm_width)
    return fail(FrameDefect::kImplausibleHand, "palm_width");
  return FrameDefect::kNone;
}

void StreamOrder::reset() {
  have_last_ = false;
  period_s_ = 0.0;
  dropped_run_ = 0;
}

void StreamOrder::rebase(const HandFrame& f) {
  have_last_ = true;
  last_id_ = f.frame_id;
  last_stamp_ = f.stamp;
  dropped_run_ = 0;
}

StreamVerdict StreamOrder::check(const HandFrame& f) {
  if (!have_last_) {
    rebase(f);
    return StreamVerdict::kInOrder;
  }
  const std::int64_t did = f.frame_id - last_id_;
  const double dt = f.stamp - last_stamp_;
  // Where the clock should be after `did` frames, by the stream's own rate so far.
  const double expected = static_cast<double>(did) * period_s_;
  // A late frame is late by a few frame periods, never by seconds: a frame from further back
  // (a replay that looped, ids and stamps restarting together) starts a new stream.
  const bool jump = !(std::abs(dt - expected) <= options_.max_jump_s) ||
                    dt < -options_.max_jump_s || did < -options_.max_id_back;
  if (!jump && did > 0 && dt >= 0.0) {
    const double period = dt / static_cast<double>(did);
    period_s_ = period_s_ > 0.0 ? period_s_ + 0.05 * (period - period_s_) : period;
    rebase(f);
    return StreamVerdict::kInOrder;
  }
  if (!jump && ++dropped_run_ <= options_.max_dropped_run) return StreamVerdict::kOutOfOrder;
  ++discontinuities_;
  rebase(f);
  return StreamVerdict::kDiscontinuity;
}

std::uint64_t DefectCounter::total() const {
  std::uint64_t t = 0;
  for (int i = 1; i < static_cast<int>(FrameDefect::kCount); ++i) t += counts_[i];
  return t;
}

std::string DefectCounter::summary() const {
  std::string s;
  for (int i = 1; i < static_cast<int>(FrameDefect::kCount); ++i) {
    if (!counts_[i]) continue;
    if (!s.empty()) s += ' ';
    s += frameDefectName(static_cast<FrameDefect>(i));
    s += '=';
    s += std::to_string(counts_[i]);
  }
  return s.empty() ? "none" : s;
}

}  // namespace sign_hand::core
