// Post-processing for the live static path: turns the classifier's per-frame answers into
// one event per held posture.
//
// The classifier answers every still frame (about 120 a second). A posture is reported when
// one label holds at least min_fraction of the last window_frames answers; it is not reported
// again while the hand keeps holding it, and is re-armed once the hand has clearly moved (or
// vanished) for rearm_after_s, so signing "1", moving away, and signing "1" again yields two
// events, while the slow drift of a held hand (above the static gate, below a real
// transition) does not. A window
// dominated by rejected answers (still hand, no confident class) yields one "rejected" event.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

namespace sign_hand::core {

struct DebouncerOptions {
  int window_frames = 12;              // answers considered (12 frames = 0.1 s at 120 fps)
  double min_fraction = 0.75;          // share of the window one label must hold
  double rearm_after_s = 0.2;          // transition-like motion that lets a posture count again
  double rearm_after_absence_s = 0.5;  // the hand out of view (or unusable) that does the same
};

struct PostureEvent {
  int label = -1;           // class index; -1 for a rejected event
  double confidence = 0.0;  // mean confidence of the window's answers for that label
  bool rejected = false;
};

class PostureDebouncer {
 public:
  explicit PostureDebouncer(const DebouncerOptions& options = {}) : options_(options) {}

  // A classified still frame: label -1 means rejected (below the confidence threshold).
  std::optional<PostureEvent> addAnswer(int label, double confidence);
  // Why a frame was not classified.
  enum class Gap {
    kDrift,    // above the static gate, but only the slow drift of a held hand or one finger
    kMotion,   // moving like a transition between postures
    kAbsence,  // no usable hand in the frame
  };
  // A frame that was not classified: breaks the current hold. A continuous run of kMotion /
  // kAbsence frames re-arms the last reported posture once it lasts rearm_after_s (if it
  // contains motion) or rearm_after_absence_s (absence alone: a dropout while the hand holds
  // still should not repeat the posture).
  void addGap(double stamp, Gap gap);
  void reset();

 private:
  struct Answer {
    int label;
    double confidence;
  };
  DebouncerOptions options_;
  std::deque<Answer> window_;
  bool have_reported_ = false;
  int reported_label_ = -2;  // -2: none; -1: a rejected event was the last report
  bool in_break_ = false;    // inside a run of kMotion / kAbsence frames
  bool break_has_motion_ = false;
  double break_start_ = 0.0;
};

}  // namespace sign_hand::core
