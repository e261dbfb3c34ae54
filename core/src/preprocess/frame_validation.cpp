#include "sign_hand/preprocess/frame_validation.h"

#include <cmath>

namespace sign_hand::core {
namespace {

constexpr double kMinUnitNorm = 0.5;  // a "unit" vector shorter than this is broken data

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

const char* frameDefectName(FrameDefect d) {
  switch (d) {
    case FrameDefect::kNone: return "none";
    case FrameDefect::kNotValid: return "not_valid";
    case FrameDefect::kNonFinite: return "non_finite";
    case FrameDefect::kZeroVector: return "zero_vector";
    case FrameDefect::kMissingFinger: return "missing_finger";
    case FrameDefect::kMultipleHands: return "multiple_hands";
    case FrameDefect::kTimeBackwards: return "time_backwards";
    default: return "unknown";
  }
}

FrameDefect validateFrame(const HandFrame& f, const ValidationOptions& options, std::string* field) {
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
  if (f.hand_direction.norm() < kMinUnitNorm) return fail(FrameDefect::kZeroVector, "hand_direction");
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
  return FrameDefect::kNone;
}

bool StreamOrder::accept(const HandFrame& f) {
  if (have_last_ && (f.frame_id <= last_id_ || f.stamp < last_stamp_)) {
    // A much lower id means the source restarted (device replugged, replay looped): start a
    // new stream after reporting this one frame.
    if (f.frame_id < last_id_ - 1000) have_last_ = false;
    return false;
  }
  have_last_ = true;
  last_id_ = f.frame_id;
  last_stamp_ = f.stamp;
  return true;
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
