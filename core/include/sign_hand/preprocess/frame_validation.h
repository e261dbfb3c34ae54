// Frame validation: the first pre-processing rule of thesis 4.2 ("drop invalid frames"),
// made explicit. Every reason a frame can be unusable has a name, so drops can be counted
// and reported per reason instead of silently vanishing.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "sign_hand/frame.h"

namespace sign_hand::core {

enum class FrameDefect : std::uint8_t {
  kNone = 0,
  kNotValid,         // the device flagged the frame invalid (no hand, tracking lost)
  kNonFinite,        // NaN or inf in some field
  kZeroVector,       // a direction or normal of (near) zero length
  kMissingFinger,    // a finger with no data (all joints at the origin)
  kMultipleHands,    // more than one hand in view and the policy refuses them
  kTimeBackwards,    // stamp or frame id not increasing (checked by StreamOrder)
  kOutOfRange,       // a position outside the device's range (ValidationOptions::range_*)
  kImplausibleHand,  // a bone or the palm longer/wider (or narrower) than a human hand's
  kTooFast,          // a palm or fingertip speed beyond a human hand's
  kCount
};
const char* frameDefectName(FrameDefect d);

// Plausibility limits (issue 15): finite but impossible values (1e30 m, a 2 m finger bone)
// are invalid frames, never classifier input. The defaults are generous: a box well beyond
// the Leap's interaction volume (about 0.6 m above the device, 150 degrees wide), and human
// hand dimensions with margin; the bundled simulated people and robot A are well inside
// (test_static_preprocess checks the bundled datasets against them).
struct ValidationOptions {
  bool reject_multiple_hands = false;  // default: keep the carried (first) hand
  Vec3 range_min{-1.0, -0.2, -1.0};    // m, device frame: every position must lie in the box
  Vec3 range_max{1.0, 1.2, 1.0};
  double max_bone_length = 0.15;  // m, any of a finger's four bones (a metacarpal ~0.07-0.1)
  double min_palm_width = 0.02;   // m, index MCP to pinky MCP (adults ~0.05-0.08)
  double max_palm_width = 0.15;
  double max_speed = 10.0;  // m/s, palm and fingertips (fast signing ~2-3 m/s)
};

// Returns the first defect found, and in *field (if given) the name of the field at fault.
FrameDefect validateFrame(const HandFrame& frame, const ValidationOptions& options = {},
                          std::string* field = nullptr);

struct StreamOrderOptions {
  // The frame ids say how many frames passed, the stamps how much time; when the two disagree
  // by more than this (a clock step of NTP, a frame stamped in the future, ids that restart,
  // a replay that loops), the stream is discontinuous: the old reference is dropped.
  double max_jump_s = 1.0;
  // A frame id this much lower than the last is a restart whatever the stamps say.
  std::int64_t max_id_back = 1000;
  // Frames out of order (id not increasing, stamp a little back) are dropped, but never more
  // than this many in a row: then the stream is taken as restarted (never drop forever).
  int max_dropped_run = 30;
};

enum class StreamVerdict : std::uint8_t {
  kInOrder,        // continues the stream
  kOutOfOrder,     // a late or repeated frame: drop it (counted as time_backwards)
  kDiscontinuity,  // a new stream starts with this frame: reset what depends on time, use it
};

// Judges each frame's place in the stream by its frame id and the source's clock (the stamp),
// against the last frame in order. Shared by the static chain, the gesture spotter, the
// recorder and the training set reader.
class StreamOrder {
 public:
  explicit StreamOrder(const StreamOrderOptions& options = {}) : options_(options) {}
  StreamVerdict check(const HandFrame& frame);
  // true if the frame continues the stream in order (a discontinuity re-bases the reference
  // and is reported false once: for callers that simply drop what is not in order).
  bool accept(const HandFrame& frame) { return check(frame) == StreamVerdict::kInOrder; }
  void reset();
  std::uint64_t discontinuities() const { return discontinuities_; }

 private:
  void rebase(const HandFrame& frame);

  StreamOrderOptions options_;
  bool have_last_ = false;
  std::int64_t last_id_ = 0;
  double last_stamp_ = 0.0;
  double period_s_ = 0.0;  // seconds per frame id, estimated from the stream (0: unknown yet)
  int dropped_run_ = 0;
  std::uint64_t discontinuities_ = 0;
};

// Counts dropped frames per defect, for the throttled reports the nodes print.
class DefectCounter {
 public:
  void add(FrameDefect d) { ++counts_[static_cast<int>(d)]; }
  std::uint64_t count(FrameDefect d) const { return counts_[static_cast<int>(d)]; }
  std::uint64_t total() const;
  std::string summary() const;  // "not_valid=3 non_finite=1" (non-zero reasons only)

 private:
  std::array<std::uint64_t, static_cast<int>(FrameDefect::kCount)> counts_{};
};

}  // namespace sign_hand::core
