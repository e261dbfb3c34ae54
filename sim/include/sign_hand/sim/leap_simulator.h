// One simulated hand in front of one simulated Leap Motion: turns the signer's intended pose
// and placement into the device's frames (120 fps, device frame, SI units), with the faults of
// tracking_params.h. The static dataset generator and the session simulator both drive it, so
// recorded data and the live stream come from the same code.
#pragma once

#include <cstdint>

#include "sign_hand/frame.h"
#include "sign_hand/sim/dropouts.h"
#include "sign_hand/sim/finger_faults.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/hand_motion.h"
#include "sign_hand/sim/occlusion_guesses.h"
#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/sensor_noise.h"
#include "sign_hand/sim/subject.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

class LeapSimulator {
 public:
  // `model` must outlive the simulator. Frames are stamped start_stamp_s + n / fps.
  LeapSimulator(const HandModel& model, const SubjectParams& subject, const TrackingParams& params,
                std::uint64_t seed, double start_stamp_s = 0.0, std::int64_t first_frame_id = 1);

  // Starts a recording of `frames` frames (<= 0: open-ended), planning its edge dropouts.
  void beginRecording(int frames = 0);
  // The next frame of a hand meant to be in `pose` at `placement` (wrist_roll_rad: the
  // forearm rotation already in the placement; occlusion grows with it).
  core::HandFrame step(const HandPose& pose, const HandPlacement& placement,
                       double wrist_roll_rad = 0.0);
  // Time passes with no hand in view and nothing recorded (between two recordings).
  void idle(double seconds);
  // The hand leaves the field of view for the next `frames` frames.
  void dropNext(int frames) { dropouts_.dropNext(frames); }

  double nextStamp() const { return start_stamp_ + static_cast<double>(frames_) / params_.fps; }
  std::int64_t nextFrameId() const { return first_frame_id_ + frames_; }
  const SubjectParams& subject() const { return subject_; }
  // Frames reported so far with the other hand type (TrackingParams::hand_type_flips), and
  // finger reports that were occlusion guesses (TrackingParams::occlusion_guesses).
  std::int64_t flippedFrames() const { return flipped_frames_; }
  std::int64_t guessedFingers() const { return guessed_fingers_; }
  const TrackingParams& params() const { return params_; }

 private:
  core::HandFrame render(const HandJoints& joints, const HandPlacement& placement,
                         const core::Vec3& palm, double occlusion);
  void estimateVelocities(core::HandFrame& frame);

  const HandModel& model_;
  SubjectParams subject_;
  TrackingParams params_;
  Rng rng_;
  HandMotion motion_;
  FingerFaults faults_;
  SensorNoise noise_;
  Dropouts dropouts_;
  // The real-recording effects draw from streams of their own: switching one on leaves the
  // numbers of everything else as they were.
  Rng flip_rng_;
  Rng guess_rng_;
  OcclusionGuesses guesses_;
  int flip_remaining_ = 0;  // frames left in the current hand-type flip
  std::int64_t flipped_frames_ = 0;
  std::int64_t guessed_fingers_ = 0;
  double start_stamp_;
  std::int64_t first_frame_id_;
  std::int64_t frames_ = 0;
  // Velocity estimate: the previous reported frame, if it was valid.
  bool have_previous_ = false;
  core::HandFrame previous_;
  int valid_run_ = 0;  // consecutive valid frames (confidence recovers after a dropout)
};

}  // namespace sign_hand::sim
