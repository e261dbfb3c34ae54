// The live static-posture chain of thesis 4.5, frame in, posture event out:
//
//   validate (4.2: drop invalid frames; NaN, zero vectors, missing fingers, time backwards)
//   -> velocity gate (palm and fingertips below 10 mm/s)
//   -> moving average over the last still frames (jitter of the distal phalanges)
//   -> posture feature -> classifier (probabilities, rejection below 0.8)
//   -> debouncer (one event per held posture)
//
// ROS-free: classifier_node is a thin wrapper over it, and the tests drive it directly.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/features/posture_feature.h"
#include "sign_hand/frame.h"
#include "sign_hand/pipeline/events.h"
#include "sign_hand/pipeline/posture_debouncer.h"
#include "sign_hand/preprocess/frame_average.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/preprocess/static_gate.h"

namespace sign_hand::core {

struct StaticRecogniserOptions {
  ValidationOptions validation;
  StreamOrderOptions order;
  StaticGate gate;                 // max_speed 0.010 m/s
  double average_window_s = 0.05;  // s of still frames averaged before classification (6 at 120/s)
  DebouncerOptions debounce;
  // A frame moves "like a transition" when at least rearm_moving_parts of the six tracked
  // parts (palm, five fingertips) move at rearm_speed (m/s) or faster. Slower motion is the
  // drift of a held hand; one fast part alone is a tracking glitch (a finger swapped with its
  // neighbour jumps). Only transitions (or the hand leaving) let a posture count again.
  double rearm_speed = 0.05;
  int rearm_moving_parts = 2;
  // A held hand drifts: a few frames over the gate with every part under rearm_speed. Up to
  // drift_ride_out_s of such drift inside a still run is skipped (neither averaged nor
  // classified) instead of restarting the averaging and debounce windows, which delayed the
  // answer to a drifting hold by 0.1-0.3 s (0: every frame over the gate restarts them).
  double drift_ride_out_s = 0.1;
  // A tracking fault makes one fingertip jump: within blip_rise_s of being under the gate it is
  // at rearm_speed or faster, every other part still under rearm_speed. Up to blip_ride_out_s
  // of such a blip inside a still run is skipped too (the hand is held; restarting the windows
  // delayed the answer to a blipping hold by 0.2-0.5 s; 0: every blip restarts them).
  double blip_rise_s = 0.05;
  double blip_ride_out_s = 0.4;
};

struct StaticRecogniserCounters {
  std::uint64_t frames = 0;            // frames offered
  DefectCounter defects;               // frames dropped by validation / ordering, per reason
  std::uint64_t discontinuities = 0;   // new streams (clock steps, restarts): state was reset
  std::uint64_t moving = 0;            // valid frames above the velocity gate
  std::uint64_t drift_ridden_out = 0;  // of those, the drift of a held hand, skipped
  std::uint64_t blips_ridden_out = 0;  // ... or one fingertip's tracking blip, skipped
  std::uint64_t classified = 0;        // averaged still frames given to the classifier
  std::uint64_t rejected_answers = 0;  // of those, below the rejection threshold
  std::uint64_t events = 0;            // accepted posture events
  std::uint64_t rejected_events = 0;   // held-but-unrecognised events
};

class StaticPostureRecogniser {
 public:
  // Throws std::invalid_argument if the feature is not the one the classifier was trained on.
  StaticPostureRecogniser(std::unique_ptr<PostureClassifier> classifier,
                          const StaticRecogniserOptions& options);

  std::optional<RecognisedPosture> process(const HandFrame& frame);
  // The same, with the frame's place in the stream judged by the caller (one StreamOrder for
  // both recognition paths: classifier_node, score_sessions); `order` is used for valid frames.
  std::optional<RecognisedPosture> process(const HandFrame& frame, StreamVerdict order);
  void reset();

  const PostureClassifier& classifier() const { return *classifier_; }
  const StaticRecogniserCounters& counters() const { return counters_; }
  // The last per-frame answer (for diagnostics), if any frame has been classified.
  const std::optional<Prediction>& lastAnswer() const { return last_answer_; }

 private:
  std::optional<RecognisedPosture> process(const HandFrame& frame, FrameDefect defect,
                                           StreamVerdict order);
  bool movesLikeATransition(const HandFrame& frame) const;
  bool blips(const HandFrame& frame);

  std::unique_ptr<PostureClassifier> classifier_;
  std::unique_ptr<PostureFeature> feature_;
  StaticRecogniserOptions options_;
  StreamOrder order_;
  SlidingAverager averager_;
  PostureDebouncer debouncer_;
  std::vector<double> features_;
  std::optional<Prediction> last_answer_;
  bool in_still_run_ = false;  // the previous usable frame was under the gate (or ridden out)
  double drift_since_ = -1.0;  // first frame of the current drift (< 0: none)
  int blip_tip_ = -1;          // the fingertip of the current blip (-1: none)
  double blip_since_ = -1.0;
  std::array<double, kFingerCount> tip_calm_{};  // latest stamp each fingertip was under the gate
  StaticRecogniserCounters counters_;
};

}  // namespace sign_hand::core
