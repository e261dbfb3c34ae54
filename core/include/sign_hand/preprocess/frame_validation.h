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
  kNotValid,        // the device flagged the frame invalid (no hand, tracking lost)
  kNonFinite,       // NaN or inf in some field
  kZeroVector,      // a direction or normal of (near) zero length
  kMissingFinger,   // a finger with no data (all joints at the origin)
  kMultipleHands,   // more than one hand in view and the policy refuses them
  kTimeBackwards,   // stamp or frame id not increasing (checked by StreamOrder)
  kCount
};
const char* frameDefectName(FrameDefect d);

struct ValidationOptions {
  bool reject_multiple_hands = false;  // default: keep the carried (first) hand
};

// Returns the first defect found, and in *field (if given) the name of the field at fault.
FrameDefect validateFrame(const HandFrame& frame, const ValidationOptions& options = {},
                          std::string* field = nullptr);

// Tells frames that go back in time (stamp or frame id not increasing) from the stream's
// order so far; a source restart (frame id far lower) is reported, then accepted.
class StreamOrder {
 public:
  // true if the frame continues the stream in order.
  bool accept(const HandFrame& frame);
  void reset() { have_last_ = false; }

 private:
  bool have_last_ = false;
  std::int64_t last_id_ = 0;
  double last_stamp_ = 0.0;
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
