// A simulated person signing a sequence of static postures in front of the Leap: each held
// 1.2-2 s, with 0.4-0.8 s transitions in which the fingers move between the poses and the hand
// wanders about the workspace, and the tracking faults of tracking_params.h throughout.
//
// The same class feeds leap_motion_node's simulator source (frame by frame, live) and writes
// the bundled session bags (tools/simulate.cpp), so both show exactly the same behaviour.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/frame.h"
#include "sign_hand/sim/gesture_performance.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/leap_simulator.h"
#include "sign_hand/sim/posture_solver.h"
#include "sign_hand/sim/robot_performer.h"
#include "sign_hand/sim/subject.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

// What the signer is doing over a run of frames (the GroundTruth message's content).
struct GroundTruthSpan {
  // Values as sign_hand/GroundTruth.msg's KIND_* constants.
  enum class Kind : std::uint8_t { kStatic = 0, kDynamic = 1, kTransition = 2 };
  Kind kind = Kind::kTransition;
  std::string label;                // the posture for kStatic, "" otherwise
  std::int64_t first_frame_id = 0;  // inclusive
  std::int64_t last_frame_id = 0;   // inclusive
  double first_stamp_s = 0.0;       // stamp of first_frame_id's frame
};

// A mixed session's sequence entry meaning "pause or move without meaning" (KIND_TRANSITION).
constexpr const char* kIdleToken = "idle";

// Appends `rounds` shuffles of `items` to *sequence (Fisher-Yates with `rng`), a round never
// starting with the entry the sequence ends on (no sign twice in a row across rounds): the
// random mixed sessions of score_sessions and of the spotting calibration.
void appendShuffledRounds(const std::vector<std::string>& items, int rounds, Rng& rng,
                          std::vector<std::string>* sequence);

struct SessionConfig {
  Mode mode = Mode::kHri;
  std::uint64_t seed = 7;
  // The signer: subject `subject_index` of `seed` (default s10: not in a training set made
  // of s00-s09), unless `subject` is given.
  int subject_index = 10;
  std::optional<SubjectParams> subject;
  // Postures in order; empty: a random sequence that never ends (no posture twice in a row).
  std::vector<std::string> sequence;
  double hold_min_s = 1.2, hold_max_s = 2.0;
  double transition_min_s = 0.4, transition_max_s = 0.8;
  double lead_in_s = 0.8;   // the hand enters the view (the first ~40 % with no hand)
  double lead_out_s = 0.6;  // ... and leaves it after the last posture
  // How far from the device axis a held posture may be, rad, and the distance spread, m.
  double workspace_half_angle_rad = 0.45;
  double distance_spread_m = 0.03;
  double start_stamp_s = 0.0;
  std::int64_t first_frame_id = 1;
  TrackingParams tracking;
  SubjectVariation variation;  // HRI signers' population (posture_styles: per-posture habits)
  // Mixed sessions: the signer also performs these dynamic gestures (gesture_library.h;
  // KIND_DYNAMIC spans), pauses with the hand lowered, and moves without meaning (the hand
  // wanders while the fingers scratch or fidget) - both KIND_TRANSITION. `sequence` may then
  // name gestures too; a random session picks a gesture with gesture_share, a pause or
  // fidget with idle_share, else a posture. Empty (the default): postures only, as before.
  // In a mixed session's sequence, kIdleToken ("idle") stands for a pause or a fidget.
  std::vector<std::string> gestures;
  // RRI: robot A, whose URDF the frames are rendered from and whose pose-table commands it
  // holds (robot_performer.h); null loads RobotPerformer::loadDefault(). HRI ignores it.
  std::shared_ptr<const RobotPerformer> robot;
  double gesture_share = 0.4;
  double idle_share = 0.2;
};

class SessionSimulator {
 public:
  // `model` (the human hand; RRI renders config.robot's instead) must outlive the simulator.
  // Throws std::invalid_argument for an unknown posture in
  // the sequence or bad durations.
  SessionSimulator(const HandModel& model, const SessionConfig& config);

  // The next frame (1/fps after the previous one). Past the end of a finite sequence the hand
  // stays out of view (invalid frames, transition span).
  core::HandFrame next();
  // The span the frame last returned by next() belongs to; complete (its last_frame_id is
  // known) from its first frame on.
  const GroundTruthSpan& span() const { return span_; }
  // true if the frame last returned by next() is the first of its span.
  bool spanStarted() const { return span_started_; }
  // true once a finite sequence has been signed and the hand has left.
  bool finished() const { return finished_; }

  const SubjectParams& subject() const { return leap_->subject(); }
  const SessionConfig& config() const { return config_; }
  // Frames a finite sequence takes (lead-in to lead-out); -1 for a random sequence.
  std::int64_t plannedFrames() const { return planned_frames_; }

 private:
  struct Segment {
    GroundTruthSpan span;
    HandPose from_pose, to_pose;
    HandPlacement from_place, to_place;
    double from_roll = 0.0, to_roll = 0.0;
    int frames = 0;
    int hidden_first = 0;       // frames at the start with the hand not yet in view
    int hidden_last = 0;        // frames at the end with the hand gone
    bool ends_session = false;  // the lead-out: finished() after its last frame
    // Mixed sessions. A gesture span follows its performance (shared: segments are copied)
    // at `gesture_base`; a fidget adds a finger flexion oscillation to the blended pose.
    std::shared_ptr<const GesturePerformance> gesture;
    HandPlacement gesture_base;
    double fidget_hz = 0.0, fidget_amplitude_rad = 0.0;
  };
  struct Target {
    HandPose pose;
    HandPlacement placement;
    double roll = 0.0;
  };
  void startNextSegment();
  void startMixedSegment();
  void pushGesture(const std::string& name);
  void pushIdle();
  int enteringFrames();  // lead-in frames for the first segment of a mixed session, else 0
  HandPlacement randomPlacement(double half_angle_rad, double roll_rad);
  Segment& pushSegment(GroundTruthSpan::Kind kind, const std::string& label, const Target& from,
                       const Target& to, int frames);
  Target holdTarget(const std::string& label);
  Target restTarget();
  std::string nextLabel();
  int framesFor(double seconds) const;

  std::shared_ptr<const RobotPerformer> robot_;  // RRI only
  const HandModel& model_;
  SessionConfig config_;
  PostureSolver solver_;
  Rng rng_;
  std::unique_ptr<LeapSimulator> leap_;
  std::deque<Segment> pending_;  // planned, not yet started (front = next)
  Segment current_;
  int frame_in_segment_ = 0;
  GroundTruthSpan span_;
  bool span_started_ = false;
  bool finished_ = false;
  bool left_view_ = false;
  std::size_t sequence_pos_ = 0;
  std::string previous_label_;
  Target last_target_;
  std::int64_t planned_frames_ = -1;
  GestureStyle gesture_style_;  // mixed sessions: how this subject gestures
  bool entered_ = false;        // mixed sessions: the hand has entered the view
};

}  // namespace sign_hand::sim
