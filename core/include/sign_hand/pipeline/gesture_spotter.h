// Continuous dynamic-gesture spotting on the live stream (thesis 5.5, then beyond it).
//
// The thesis buffers 30 frames, classifies the block if every frame is valid and moving, and
// throws it away otherwise: a gesture is found only if it happens to line up with a block.
// Here a gesture is found wherever it starts:
//
//   every frame      validate, 21-D feature (gesture_feature.h), moving? (velocity routing:
//                    some part at or above 10 mm/s, the complement of the static gate),
//                    into a history of the last max_duration_s
//   every evaluate_period_s (default 0.05 s, i.e. every 6th frame at 120 frames/s):
//                    for every window length D in [min_duration_s, max_duration_s] ending
//                    now, resample the history the thesis' way (one frame every
//                    sample_period_s = 0.2 s), require a share of moving frames, apply the
//                    thesis 5.2 pre-processing (invalid ends, interpolation, trimming of
//                    still ends, > 30 % trimmed drops, hand up), and ask the ND-DTW model
//   candidates       a window whose DTW distance is within its class threshold; its score is
//                    distance / threshold (< 1)
//   post-processing  overlapping candidates compete; the best (lowest score) is reported as
//                    soon as its end is certain, which is first of:
//                    - the motion stopped where the match ends and a new movement began: every
//                      part slower than end_stop_speed for end_stop_s, starting at most
//                      end_stop_lead_s before the candidate's end, then a part at
//                      end_onset_speed within end_onset_s (a brisk start: the next movement;
//                      a gesture's own pauses and reversals pick up slowly), and the candidate
//                      is a whole gesture (complete(): its window fits the whole of its class's
//                      templates at least as well as any proper start of them, within
//                      end_complete_ratio). It is reported once unbeaten for end_stop_confirm_s,
//                      and windows reaching more than end_stop_reach_s past the stop (into the
//                      next movement) no longer replace it: a match stops where the gesture
//                      stops;
//                    - otherwise as before: unbeaten for confirm_after_s, its end end_settle_s
//                      in the past, and the hand still for end_still_s (a whole gesture only,
//                      as complete() above: a shape-change gesture holds its shape still
//                      halfway through), or the palm moved on
//                      end_palm_travel_m (a transition), or every window starting with it has
//                      been tried.
//                    Windows that start before the end of a reported gesture are ignored
//                    afterwards: one report per gesture, wherever it began. The same label
//                    again, starting within repeat_gap_s of that end, must fit better than the
//                    report (the gesture's tail, the transition and a held posture of its own
//                    handshape otherwise come out as a second one).
//
// Idle hands (held postures, a lowered hand) never reach the classifier (not moving); movement
// that means nothing (fidgeting, wandering) is rejected by the DTW's per-class thresholds.
//
// Work per frame: one history push (allocation-free once the ring is full) and, on an
// evaluation frame, a few dozen DTW matches of ~6 x 21 smoothed frames (a few µs each):
// well within one frame period (tools/bench_spotter measures it).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/dynamic/gesture_preprocess.h"
#include "sign_hand/frame.h"
#include "sign_hand/pipeline/events.h"
#include "sign_hand/preprocess/frame_validation.h"

namespace sign_hand::core {

struct GestureSpotterOptions {
  ValidationOptions validation;
  StreamOrderOptions order;
  double moving_speed = 0.010;       // m/s: a frame moves when a part is this fast (thesis 10 mm/s)
  double min_moving_fraction = 0.5;  // of a window's resampled usable frames, after trimming
  double sample_period_s = 0.2;      // the thesis' recording step (5 frames per second)
  // Shortest window tried: gestures take 4-6 s, and their moving part, still ends trimmed, at
  // least ~3.4 s; shorter windows fitted a gesture's tail, the transition and a held posture
  // (2.6 -> 3.4 s on simulated signers s20-29 ... s140-149: precision +0.3 to +2 points, recall
  // -0.33 in two groups of seven, a third less work per frame).
  double min_duration_s = 3.4;
  double max_duration_s = 6.6;       // longest window tried (30 frames x 0.2 s plus margin)
  double duration_step_s = 0.4;      // window lengths tried: min, min + step, ..., max
  double evaluate_period_s = 0.05;   // how often windows ending at the newest frame are tried
  double confirm_after_s = 0.2;      // a candidate is reported after this long unbeaten ...
  double end_settle_s = 0.2;         // ... and once its end lies this far in the past,
  double end_still_s = 0.5;          // ... and the hand has been still this long (s), or
  double end_palm_travel_m = 0.015;  // ... the palm has moved this far since (m): gone elsewhere
  // The motion stops (see the post-processing above; calibrated on simulated signers s20-s29,
  // docs/results.md):
  double end_stop_speed = 0.02;     // m/s: every part slower than this ...
  double end_stop_s = 0.05;         // ... for this long is a stop,
  double end_stop_lead_s = 0.3;     // ... beginning at most this long before the match's end;
  double end_onset_speed = 0.05;    // m/s: a part this fast ...
  double end_onset_s = 0.2;         // ... within this long after the stop: a new movement
  double end_complete_ratio = 1.0;  // whole template vs best proper prefix; <= 0: no check
  double end_stop_confirm_s = 0.1;  // unbeaten this long, then reported
  double end_stop_reach_s = 0.1;    // later windows ending this far past the stop: ignored
  // A partial candidate (not complete(), above) whose gestureReturnRatio() exceeds this (<= 0: off)
  // is ended by end_palm_travel_away_m of palm travel instead of end_palm_travel_m (calibrated on
  // simulated signers s20-s29, s50-s59, s120-s129: the palm moves 15-30 mm as the wrist rolls).
  double end_travel_return_ratio = 0.7;
  // A whole candidate whose gestureReturnRatio() is at most end_quiet_return_ratio, and a stop
  // (end_stop_speed) of end_quiet_stop_s beginning at most end_stop_lead_s before its end: over,
  // whatever follows (<= 0: off).
  double end_quiet_return_ratio = 0.2;
  double end_quiet_stop_s = 0.15;
  double end_palm_travel_away_m = 0.03;
  double max_gap_s = 0.1;             // a resampled instant with no frame this close is invalid
  double refractory_overlap_s = 0.4;  // a later window may overlap a reported one by this much
  // A window of the label just reported that starts before this long (s) after that report's end
  // must fit better (a lower score) than it: else it is the reported gesture's tail matched again
  // (with the transition and a held posture of the gesture's own handshape; on simulated signers
  // s20-29 ... s140-149 those started -0.4 to 0.54 s after the report's end; 0.5 -> 0.6 s took
  // the last false alarm out of s70-s79). < 0: off.
  double repeat_gap_s = 0.6;
  GesturePreprocessOptions preprocess;
};

struct GestureSpotterCounters {
  std::uint64_t frames = 0;              // offered
  DefectCounter defects;                 // unusable frames (kept in the history as gaps)
  std::uint64_t discontinuities = 0;     // new streams (clock steps, restarts): history reset
  std::uint64_t moving = 0;              // usable frames at or above moving_speed
  std::uint64_t evaluations = 0;         // evaluation instants
  std::uint64_t windows = 0;             // windows built
  std::uint64_t windows_still = 0;       // refused: too few moving frames (static side's)
  std::uint64_t windows_dropped = 0;     // refused by the 5.2 pre-processing
  std::uint64_t windows_classified = 0;  // given to the DTW
  std::uint64_t windows_rejected = 0;    // of those, beyond every class threshold
  std::uint64_t candidates = 0;          // within a class threshold
  std::uint64_t gestures = 0;            // reported
  std::uint64_t ended_by_stop = 0;       // of those, when the motion stopped (see above)
  std::uint64_t partial_candidates = 0;  // candidates that fit only the start of a gesture
  std::uint64_t pending_at_end = 0;      // a candidate still unconfirmed when flush() was called
};

// A window given to the DTW (moving enough, through the 5.2 pre-processing), accepted or not:
// what GestureSpotter::setWindowObserver() sees, for calibrating the rejection on whole
// streams (eval/spotting_gamma_calibration.h) and for diagnosing a missed gesture.
struct SpotterWindow {
  std::int64_t first_frame_id = 0, last_frame_id = 0;  // the nearest frames, as trimmed
  double first_stamp = 0.0, last_stamp = 0.0;
  const TimeSeries* series = nullptr;         // pre-processed, before the model's prepare()
  const DtwPrediction* prediction = nullptr;  // the spotter's own (pruned) prediction
};

// How far a window's last frame lies from its first (Euclidean, the DTW's local cost) over the
// farthest any of its frames gets from the first: 0 for a movement that comes back to where it
// began (each of the ten gestures does), near 1 for one that stops at its farthest point (the
// turn of a wrist roll, the held shape of a shape change). 0 for fewer than two frames or no
// movement.
double gestureReturnRatio(const TimeSeries& window);

// "stop", "quiet", "rest", "travel", "exhausted", "flush": SpottedGesture::end by name.
const char* gestureEndName(SpottedGesture::End end);

class GestureSpotter {
 public:
  using WindowObserver = std::function<void(const SpotterWindow&)>;

  // Throws std::invalid_argument for an untrained model, a model of another feature than
  // the 21-D gesture feature, or options out of range.
  GestureSpotter(std::shared_ptr<const DtwClassifier> model, const GestureSpotterOptions& options);

  // One frame of the stream, in order. Returns the gesture this frame's arrival confirmed, if
  // any. A late frame is dropped (time_backwards); a discontinuity (StreamOrder) reports the
  // pending candidate, restarts the history and counts in counters().discontinuities.
  std::optional<SpottedGesture> process(const HandFrame& frame);
  // The same, with the frame's place in the stream judged by the caller (one StreamOrder for
  // both recognition paths: classifier_node, score_sessions).
  std::optional<SpottedGesture> process(const HandFrame& frame, StreamVerdict order);
  // The stream has ended: reports the candidate still waiting for confirmation, if any
  // (a gesture in progress that never completed is not a candidate and is not reported).
  std::optional<SpottedGesture> flush();
  void reset();
  // Called for every window given to the DTW, during process(); empty: none (the default).
  void setWindowObserver(WindowObserver observer) { observer_ = std::move(observer); }

  const DtwClassifier& model() const { return *model_; }
  const GestureSpotterOptions& options() const { return options_; }
  const GestureSpotterCounters& counters() const { return counters_; }
  // The pending (best unconfirmed) candidate.
  const std::optional<SpottedGesture>& pending() const { return pending_; }
  // The earliest start (stamp) of the windows the latest evaluation gave to the DTW (moving
  // enough, passing pre-processing), accepted or not; +inf if none. Anything after it lies in
  // movement that is still being matched against the gestures.
  double matchingFrom() const { return matching_from_; }

 private:
  struct Entry {
    std::int64_t frame_id = 0;
    double stamp = 0.0;
    bool usable = false;
    bool moving = false;
    double speed = 0.0;  // fastest part, m/s
    Vec3 palm = Vec3::Zero();
    std::array<double, kGestureFeatureDimension> feature{};
  };
  void evaluate(const Entry& newest);
  // Builds the resampled window [t_end - duration, t_end]; false if it has no usable frame.
  bool buildWindow(double t_end, double duration);
  std::optional<SpottedGesture> classifyWindow();
  std::optional<SpottedGesture> confirm(const Entry& newest);
  SpottedGesture report(const Entry& newest, SpottedGesture::End end);
  double pendingPalmTravel() const;
  void trackStops(const Entry& e);
  void clearStops();
  // The pending candidate ended where the motion stopped, and it is a whole gesture.
  bool pendingEndedByStop() const;
  // The best cost of `window` against the whole of its class's templates over the best against
  // any proper prefix of them (open-end DTW on the template's side): < 1, the window fits the
  // start of the gesture better than all of it.
  double wholeOverPrefix(const TimeSeries& window, int label);

  std::shared_ptr<const DtwClassifier> model_;
  GestureSpotterOptions options_;
  StreamOrder order_;
  std::deque<Entry> history_;
  double last_evaluation_ = -1e300;
  double reported_until_ = -1e300;  // stamp of the end of the last reported gesture
  int reported_label_ = -1;         // the last reported gesture's class, and its score
  double reported_score_ = 0.0;
  std::optional<SpottedGesture> pending_;
  double pending_since_ = 0.0;  // stamp at which pending_ was last improved
  double matching_from_ = std::numeric_limits<double>::infinity();
  double still_since_ = std::numeric_limits<double>::infinity();  // current still run's start
  // Stops (all parts under end_stop_speed): the current slow run's start; the latest run that
  // lasted end_stop_s, its start and its latest frame; the latest such stop a brisk movement
  // followed (its latest frame).
  double slow_since_ = std::numeric_limits<double>::infinity();
  double stop_start_ = -1e300, stop_last_ = -1e300, onset_stop_ = -1e300;
  bool pending_complete_ = false;  // the pending candidate is a whole gesture
  double pending_return_ = 0.0;    // returnRatio() of the pending candidate's window
  struct PaddedTemplate {
    int length = 0;
    std::vector<double> frames;  // padded (dtw_distance.h)
  };
  std::vector<std::vector<PaddedTemplate>> class_templates_;  // the model's, as matched, per class
  std::vector<double> dp_query_, dp_rows_, dp_cost_;
  // Scratch, reused across evaluations.
  std::vector<const Entry*> window_entries_;
  RawGesture raw_;
  TimeSeries series_;
  DtwWorkspace workspace_;
  GestureSpotterCounters counters_;
  WindowObserver observer_;
};

}  // namespace sign_hand::core
