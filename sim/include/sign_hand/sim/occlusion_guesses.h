// Partial occlusion as a real Leap reports it (issue 10 item 6): a finger hidden behind the
// others or behind the palm for a stretch of frames keeps all four bones in the frame (LeapC
// has no per-bone visibility), but at the SDK's guess of it rather than where it is. The guess
// pulls the finger toward a relaxed shape plus an error held for the whole stretch, so the
// reported joints stay finite and plausible, only wrong. Magnitudes: tracking_params.h and
// docs/simulator.md.
#pragma once

#include <array>

#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/subject.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

class OcclusionGuesses {
 public:
  OcclusionGuesses(const HandModel& model, const SubjectParams& subject,
                   const TrackingParams& params);

  // Replaces hidden fingers of `joints` (the hand in `pose`, palm frame) by the guess and
  // advances 1/fps. Does nothing unless params.enabled and params.occlusion_guesses. Returns
  // the number of fingers reported from a guess in this frame.
  int apply(HandJoints& joints, const HandPose& pose, double wrist_roll_rad, Rng& rng);

  // The weight of the guess in finger f's report now, 0..occlusion_guess_weight (for tests).
  double weight(int finger) const;

  // The relaxed finger the SDK falls back to (assumption: a lightly flexed hand at rest).
  static FingerAngles relaxed(int finger);

 private:
  struct Stretch {
    double start = -1.0;  // s; < 0: the finger is seen
    double duration = 0.0;
    FingerAngles error{};  // rad, held for the stretch
  };

  const HandModel& model_;
  SubjectParams subject_;
  TrackingParams p_;
  double dt_;
  double t_ = 0.0;
  std::array<Stretch, core::kFingerCount> stretch_{};
};

}  // namespace sign_hand::sim
