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
  int window_frames = 12;      // answers considered (12 frames = 0.1 s at 120 fps)
  double min_fraction = 0.75;  // share of the window one label must hold
  double rearm_after_s = 0.2;  // clear motion/absence that lets the same posture count again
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
  // A frame that was not classified (moving, invalid, no hand): breaks the current hold.
  // clear_break: the hand left or moved like a transition (not just drifted), which is what
  // re-arms the last reported posture.
  void addGap(double stamp, bool clear_break = true);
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
  bool in_break_ = false;     // inside a run of clear-break gap frames
  double break_start_ = 0.0;
};

}  // namespace sign_hand::core
