// Arbitration between the static and the dynamic path, by motion (both paths on).
//
// The arbiter watches every frame's motion itself and decides each posture the moment its
// hold completes; it never holds postures back for a fixed time.
//
//   hold        A posture counts when the hand has been still (all six speeds under the
//               static gate) for hold_s without a break. The static recogniser answers a
//               little earlier (its averaging + debounce windows); the arbiter keeps that
//               answer until the still run reaches hold_s and emits it on that frame. A still
//               run (drift under wobble_speed for up to wobble_max_s does not break it)
//               ended by movement faster than wobble_speed before hold_s was a transitional
//               handshape (the hand slowing between two movements): its answer is dropped,
//               never emitted. Ended by slower drift, the hold goes on with the next run (the still
//               time before the drift counts towards hold_s).
//   onset       While the hold builds up, the speeds must not be rising: a hand that has just
//               come to rest and is starting the next movement (a gesture leaving its first
//               handshape: minimum-jerk motion starts slowly, under the gate for a while) shows
//               its largest speeds at the end of the run. The hold completes only on a frame
//               on which no fingertip's speed relative to the palm has kept rising for
//               onset_frames (or risen and stayed up), and which is under the gate or drifts
//               as a whole: the hand moving together, its shape unchanged (a signer re-placing
//               a held posture), carries the posture; a gesture or a transition changes the
//               shape or turns the hand, which moves the fingertips against the palm.
//   gesture     The movement that led into the hold tells a gesture's held handshape ("one"
//               5 -> 1 -> 5, "four", the held "A" of grab) from a posture: a gesture changes the
//               handshape in place, the fingers moving for a second or more while the palm stays
//               put; a transition between postures is short (0.4-0.8 s) and carries the palm
//               across the workspace (simulated signers: the palm moves a few mm in a gesture,
//               moves 18 mm or more in a transition). A hold after at least gesture_motion_s of
//               movement in which the palm moved less than gesture_palm_travel_m is a gesture's
//               handshape: it is never emitted (counted as in_gesture), unless the shape change
//               into the hold started with the palm and was short (transition_shape_lead_s: a
//               transition run on from a gesture's end without a rest). The rotation gestures (no,
//               good, ok, L, love) keep their handshape while the forearm rolls, which the gate
//               sees as motion, so they never complete a hold at all.
//               The same handshape answered again after the whole hand moved with its shape
//               unchanged (a re-placement: no two fingertips at reshape_speed against the palm,
//               which re-arms the recogniser) is still that gesture's held handshape.
//               A gesture re-placed mid-way (the fingers closing for a second with the palm in
//               place, then the signer shifting the whole hand while they go on) is one too: the
//               shape changed for gesture_motion_s without a dip (a transition starts from rest,
//               and a gesture's end comes to rest), the palm began to move gesture_shape_lead_s
//               or more after the shape did, and moved less than gesture_replace_travel_m.
//   caution     Handshapes that begin gestures (the open hand "5": grab, click, one, four, no)
//               use the whole look-ahead (posture_hold + cautious_wait_s, within the 0.3 s
//               budget) and are decided then: dropped if a fingertip's speed relative to the
//               palm rises on a line (the index of "click" leaves the open hand at a few mm/s,
//               under what onset sees), else out. A fingertip moving one way against the
//               palm then (its mean velocity over steady_frames at steady_speed: the index of
//               "click" through a jitter burst that breaks the line fit) makes it wait
//               steady_wait_s more: still moving one way, it is dropped; else it goes out. A hold
//               that a movement starting kept waiting never starts over after it (a dropout,
//               drift): that movement broke it.
//   entry       A hold entered by a movement of one part alone (a tracking glitch: a finger
//               jumps and stays) is no posture; postures are entered by transitions (or the
//               glitch ends and the hand shows again the posture whose hold it broke, unless
//               that was a gesture's held handshape: the gesture's own finger moved).
//   space       A hold outside the signing space (a hand resting low and far) is no posture.
//   spotter     A posture whose hold lies inside the spotter's pending (unconfirmed) candidate
//               waits for it; a reported gesture drops the postures it covers.
//
// Order is kept: postures go out oldest first, and a reported gesture first releases the
// postures that came before it.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/frame.h"
#include "sign_hand/pipeline/events.h"
#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/preprocess/static_gate.h"

namespace sign_hand::core {

struct ArbiterOptions {
  ValidationOptions validation;
  StaticGate gate;       // still: palm and fingertips under 10 mm/s
  double hold_s = 0.25;  // still this long (s) before a posture counts
  // A movement is starting when one part's speed has risen over the last onset_frames frames
  // (0.1 s at 120 frames/s) in at least onset_monotony of the steps, by onset_rise (m/s) in
  // all, to at least onset_speed (m/s).
  int onset_frames = 12;
  double onset_monotony = 0.6;  // 0.75 missed a third of the slow starts (the click gesture)
  double onset_rise = 0.002;
  double onset_speed = 0.006;
  // Look-ahead within the latency budget: a hold whose fingertip's speed (relative to the palm)
  // has risen by trend_rise (m/s) from its lowest in the run, over its last few frames, may be a
  // slow start (the index of "click" leaving the open hand bends at the gate's speed for 0.3 s):
  // it waits up to trend_wait_s past hold_s for the onset to show (then never before it clears)
  // and completes when the rise has gone or the wait is over.
  double trend_rise = 0.003;
  double trend_wait_s = 0.05;
  // After the wait a rise that went on smoothly (never falling back by more than trend_fall_max,
  // m/s: a jitter burst swings up and down at 7 Hz, a slow start does not) and on a line (the
  // newest rise_fit_frames fit with r^2 >= rise_fit_r2, rising: a burst just starting has not
  // fallen back yet either) is a movement starting: the hold is dropped. Any other waiting hold
  // completes then.
  double trend_fall_max = 0.002;
  // Handshapes that begin gestures (comma-separated labels: the open hand "5" starts grab, click,
  // one, four and no): their hold completes only cautious_wait_s past hold_s (within the latency
  // budget), and is dropped then if a fingertip's speed relative to the palm over the newest
  // rise_fit_frames frames rises on a line (slope rise_fit_slope..rise_fit_max_slope, m/s per s,
  // fit r^2 >=
  // rise_fit_r2) to rise_fit_speed (m/s) or more, its mean over the newest 6 frames: the slow
  // start of "click" (the index bends at the gate's speed) that onset and trend do not see yet.
  std::string cautious_labels = "5";
  double cautious_wait_s = 0.05;
  int rise_fit_frames = 18;
  double rise_fit_slope = 0.015;
  double rise_fit_max_slope = 0.2;  // steeper: a jitter burst or a tracking blip starting
  double rise_fit_r2 = 0.75;
  double rise_fit_speed = 0.004;
  // ... and, then, if a fingertip has been moving steadily against the palm: the mean of its
  // velocity (a vector, relative to the palm) over the newest steady_frames frames is
  // steady_speed (m/s) or faster. A held hand's fingertips wander and jitter about a place (the
  // 7 Hz jitter's velocity cancels over a period, the wander stays under ~6 mm/s); a gesture
  // leaving the handshape moves one way (the index of "click" at 8-17 mm/s 0.3 s into its
  // hold, often through a jitter burst that breaks the line fit). Such a hold waits up to
  // steady_wait_s more: the motion still steady then is a movement starting (dropped), else
  // the posture goes out (a jitter burst that started one way has turned). steady_speed 0: off.
  int steady_frames = 18;
  double steady_speed = 0.007;
  double steady_wait_s = 0.1;
  double gesture_motion_s = 1.0;        // movement at least this long before the hold ...
  double gesture_palm_travel_m = 0.02;  // ... with the palm within this distance: a gesture
  // ... unless the shape change into the hold began with the palm moving (the palm over the gate
  // within transition_shape_lead_s of the shape) and lasted less than gesture_motion_s: a
  // transition (a gesture reshapes the hand in place for 1.5 s or more).
  double transition_shape_lead_s = 0.1;
  // A gesture re-placed: the shape changed for gesture_motion_s without a dip of shape_dip_s
  // (every fingertip under the gate relative to the palm), and the palm, wherever it went, began
  // to move only gesture_shape_lead_s or more after the shape did (0: off).
  double gesture_shape_lead_s = 0.3;
  double shape_dip_s = 0.025;
  double gesture_replace_travel_m = 0.04;  // ... and moved less than this (a re-placement)
  double motion_break_s = 0.3;  // a still run this long ends a movement (shorter: a pause in it)
  // A held hand drifts: a few frames over the gate but under wobble_speed (m/s), for at most
  // wobble_max_s, do not break a hold (the static recogniser's "drift"; a transition is faster).
  double wobble_speed = 0.05;
  double wobble_max_s = 0.1;
  // Excursions a held posture rides out without a break (its hold clock runs on, and it may
  // complete during them when no part shows a movement starting):
  //   blip   one fingertip alone jumps over wobble_speed within blip_rise_s of being under the
  //          gate (a tracking fault: a finger swapped with its neighbour, snapped), the other
  //          parts under wobble_speed, for at most blip_max_s;
  //   drift  the whole hand moving together (fingertips relative to the palm under the gate,
  //          every part under wobble_speed: the signer re-placing the hand) for at most
  //          rigid_drift_max_s;
  //   jitter every part under wobble_speed (distal-phalanx jitter bursts) for wobble_max_s;
  //   dropout no usable hand for at most dropout_max_s (it cannot complete then).
  double blip_rise_s = 0.05;
  double blip_max_s = 0.4;
  double rigid_drift_max_s = 0.4;
  double dropout_max_s = 0.15;
  // A hold interrupted by drift only (under wobble_speed) or a dropout shorter than
  // absence_break_s starts over with the next still run instead of being dropped: the static
  // recogniser does not answer twice for one held posture (its re-arming rules are the same).
  double absence_break_s = 0.5;
  double drift_break_max_s = 0.5;  // ... and only within this long of its previous start
  double fast_break_s =
      0.2;  // movement over wobble_speed this long ends it (as it re-arms the recogniser)
  // A hold must be entered the way a posture is: by the hand arriving (out of view since the
  // recogniser's previous answer) or by a movement since that answer in which at least
  // min_moving_parts of the six parts went over wobble_speed together.
  // After a movement of one part alone the recogniser answers only when the label changed
  // without a transition: a tracking glitch (a finger swapped with its neighbour jumps and
  // stays there) or a twitch of one finger in a gesture, never a posture.
  int min_moving_parts = 2;
  // A movement in which fewer than min_moving_parts fingertips ever moved at reshape_speed (m/s)
  // or faster relative to the palm kept the handshape (the signer re-placing the whole hand;
  // a transition between postures turns the hand and changes its shape, 25-200 mm/s): the same
  // label answered after it is the same hold's (a gesture's held handshape stays one).
  double reshape_speed = 0.02;
  // The signing space: a hand resting far off (a pause, the hand lowered and relaxed) holds
  // still too, in a shape near "5". Holds with the palm further than max_palm_distance_m from
  // the device or more than max_palm_angle_rad off its axis (+y, up) are not postures. The
  // simulated signers sign within 0.36 m and 26 deg and rest at 0.45 m, 40 deg.
  double max_palm_distance_m = 0.42;
  double max_palm_angle_rad = 0.61;  // 35 deg
  // A gesture "covers" postures this close to its matched ends too (0.8 s lost 7 % of the
  // postures held just before a gesture on the mixed sessions; 0.3 s none).
  double slack_s = 0.3;
};

struct ArbiterCounters {
  std::uint64_t frames = 0;
  std::uint64_t postures_in = 0;  // answers of the static recogniser
  std::uint64_t postures_released = 0;
  std::uint64_t postures_transitional = 0;   // the hold broke before hold_s: dropped
  std::uint64_t postures_in_gesture = 0;     // held handshape of a gesture (motion): dropped
  std::uint64_t postures_superseded = 0;     // inside a reported gesture: dropped
  std::uint64_t postures_outside_space = 0;  // held outside the signing space: dropped
  std::uint64_t postures_after_glitch = 0;   // entered by a one-part movement: dropped
};

// Why the arbiter dropped an answer: each reason has one name (the drop observer's) and one
// counter (ArbiterCounters), in one table (recognition_arbiter.cpp, kDropReasons).
enum class DropReason {
  kMovedOn,          // transitional: the hand moved on before the hold completed
  kHandGone,         // transitional: the hand left before it completed
  kNewStillRun,      // transitional: drift broke it, too long ago to restart
  kMovementStarted,  // transitional: a movement starting kept it waiting, then broke it
  kAnsweredOutside,  // transitional: answered outside a still run the arbiter saw
  kSmoothRise,       // transitional: the rise seen at posture_hold went on smoothly
  kSteadyMotion,     // transitional: a fingertip moving one way against the palm
  kCautiousRising,   // a cautious label's fingertip speed rising on a line
  kCautiousSteady,   // a cautious label's fingertip moving one way against the palm
  kStreamEnded,      // transitional: the stream ended before it completed
  kInGesture,        // a gesture's held handshape (by the motion before the hold)
  kOutsideSpace,     // held outside the signing space
  kAfterGlitch,      // entered by a one-part movement
  kSuperseded,       // inside a reported gesture
};
const char* dropReasonName(DropReason reason);

// A released posture with the timing of its hold (for latency figures).
struct ArbitratedPosture {
  RecognisedPosture posture;  // frame_id / stamp: the frame that completed the hold
  std::int64_t hold_first_frame_id = 0;
  double hold_first_stamp = 0.0;  // the first still frame of the hold
  double hold_complete_stamp = 0.0;
  // The first frame of the still run the hold completed in: later than hold_first_stamp when
  // drift (over the gate for more than wobble_max_s) interrupted the hold.
  double hold_stable_stamp = 0.0;
};

class RecognitionArbiter {
 public:
  explicit RecognitionArbiter(const ArbiterOptions& options = {});

  // Every frame, in order, before the static recogniser's answer for it is added.
  void observe(const HandFrame& frame);
  // The static recogniser's answer on the newest observed frame.
  void addPosture(const RecognisedPosture& posture);
  // A reported gesture: drops the waiting postures it covers and returns those before it,
  // oldest first, to be published ahead of the gesture.
  std::vector<ArbitratedPosture> addGesture(const SpottedGesture& gesture);
  // The postures decided by now (the newest observed frame), oldest first. `pending`: the
  // spotter's unconfirmed candidate; postures whose hold lies inside it wait.
  std::vector<ArbitratedPosture> release(const std::optional<SpottedGesture>& pending);
  // The stream ended: postures whose hold had completed go out, the rest are dropped.
  std::vector<ArbitratedPosture> flush();

  // Diagnostics (score_sessions --verbose): called with every answer the arbiter drops and why
  // ("transitional: moved on", "cautious: rising", "in gesture", "superseded", ...).
  using DropObserver = std::function<void(const ArbitratedPosture&, const std::string& why)>;
  void setDropObserver(DropObserver observer) { drop_observer_ = std::move(observer); }

  std::size_t waiting() const { return queue_.size(); }
  const ArbiterCounters& counters() const { return counters_; }
  // Diagnostics: is the hand, at the newest frame, in a still run, and since when.
  bool still() const { return still_; }
  double stillSince() const { return still_since_; }

 private:
  struct Entry {
    ArbitratedPosture out;
    std::uint64_t run = 0;       // the still run it was answered in
    bool complete = false;       // the hold reached hold_s
    bool broken = false;         // the hand moved on (or left) before: a transitional handshape
    double run_start = 0.0;      // the hold is counted from here (the latest still run)
    bool in_gesture = false;     // the movement before the hold was a gesture's
    bool outside_space = false;  // the hold completed outside the signing space
    bool after_glitch = false;   // the hold was entered by a one-part movement
    bool trend = false;          // a fingertip's speed was rising when the hold reached hold_s
    bool onset_held = false;     // a movement starting kept the hold from completing
    bool steady = false;         // a fingertip moved one way at its cautious decision
    DropReason why = DropReason::kMovedOn;  // why it broke (when broken)
  };
  struct Moving {
    double stamp;
    Vec3 palm;
  };
  bool covers(const SpottedGesture& g, double stamp) const;
  bool gestureBeforeHold() const;
  bool reshapedBeforePalmMoved() const;
  bool cautious(const std::string& label) const;
  bool risesSmoothly() const;
  bool movesSteadily() const;
  bool lineFit(std::size_t part, double* slope, double* r2) const;
  double palmTravel() const;
  void noteShapeAndPalm(const HandFrame& frame, double shape_speed);
  bool inSigningSpace(const HandFrame& frame) const;
  bool ridesOut(const HandFrame& frame, double shape_speed);
  void noteExcursion(double stamp);
  void updateEntries();
  void breakWaitingHolds(DropReason why);
  // A completed hold that is no posture (a gesture's handshape, outside the space, a glitch).
  std::optional<DropReason> refused(const Entry& e) const;
  void drop(const Entry& e, DropReason why);

  ArbiterOptions options_;
  DropObserver drop_observer_;
  std::deque<Entry> queue_;
  ArbiterCounters counters_;
  // Motion state.
  bool have_frame_ = false;
  std::int64_t newest_id_ = 0;
  double newest_stamp_ = 0.0;
  bool still_ = false;
  std::uint64_t run_ = 0;  // increments with every new still run
  std::int64_t still_first_id_ = 0;
  double still_since_ = 0.0;
  double still_last_ = 0.0;  // the latest frame of the latest still run
  double absent_since_ = -1.0;
  double fast_since_ =
      -1.0;  // first frame of the current run of frames over wobble_speed     // first frame of the
             // current dropout (< 0: none)     // first frame of the current wobble (< 0: none)
  bool run_onset_ = false;         // the current run shows a movement starting
  bool usable_ = false;            // the newest frame shows a usable hand
  double excursion_since_ = -1.0;  // first frame over the gate in the current run (< 0: none)
  double quiet_since_ = 0.0;       // first still frame after the run's latest excursion/dropout
  std::int64_t quiet_first_id_ = 0;
  double run_excursions_s_ = 0.0;   // time the current run spent in excursions and dropouts
  double excursion_last_ = -1.0;    // latest frame of the run that was over the gate or missing
  int blip_part_ = -1;              // the fingertip of the current blip (-1: none)
  bool blip_since_answer_ = false;  // a hold rode out a blip since the recogniser's last answer
  bool excursion_rigid_ = true;     // the current excursion moved the hand as a whole so far
  std::array<double, kFingerCount> tip_calm_{};  // latest stamp each fingertip was under the gate
  std::array<bool, kFingerCount> blipped_{};     // fingertips that blipped in this run: no onset
  bool in_space_ = false;                        // the newest frame's palm is in the signing space
  bool run_in_gesture_ = false;     // the movement before the current run was a gesture's
  bool run_after_glitch_ = false;   // ... moved one part only
  int movement_parts_ = 0;          // most parts over wobble_speed in a frame since the last answer
  bool movement_absent_ = true;     // the hand was out of view since the last answer
  bool movement_reshaped_ = false;  // two fingertips at reshape_speed since the last answer
  std::uint64_t last_answer_run_ = 0;    // the still run of the recogniser's newest answer
  std::string last_answer_label_;        // the newest answer of the recogniser ...
  bool last_answer_emitted_ = false;     // ... and whether it went out
  bool last_answer_in_gesture_ = false;  // ... or was a gesture's held handshape
  using PartSpeeds = std::array<double, kFingerCount>;  // fingertips relative to the palm, m/s
  std::deque<PartSpeeds> run_speeds_;                   // the newest onset_frames frames of the run
  std::deque<PartSpeeds> fit_speeds_;                   // ... and its newest rise_fit_frames
  std::deque<double> fit_stamps_;                       // ... their stamps
  using PartVelocities = std::array<Vec3, kFingerCount>;  // ... as vectors
  std::deque<PartVelocities> steady_velocities_;          // ... the newest steady_frames
  std::vector<std::string> cautious_;                     // cautious_labels, parsed
  PartSpeeds run_min_speeds_{};      // each fingertip's lowest relative speed in the run
  PartSpeeds run_peak_speeds_{};     // ... its highest since that lowest
  PartSpeeds run_falls_{};           // ... and its largest fall from a peak since then
  bool run_trend_ = false;           // a fingertip's speed has risen in the run (trend_rise)
  bool run_smooth_trend_ = false;    // ... without falling back (trend_fall_max)
  double motion_start_ = 0.0;        // first moving frame of the current movement
  double motion_last_ = -1e300;      // its latest moving frame
  std::deque<Moving> motion_;        // moving frames of the current movement, last gesture_motion_s
  double shape_since_ = -1.0;        // first frame of the current run of shape movement (< 0: none)
  double shape_last_ = -1.0;         // its latest frame
  double shape_quiet_since_ = -1.0;  // first frame of the current dip in it (< 0: none)
  bool palm_moving_ = false;         // the palm was over the gate on the previous usable frame
  double palm_lead_ = 0.0;  // shortest shape time before the palm started to move, in the run
};

}  // namespace sign_hand::core
