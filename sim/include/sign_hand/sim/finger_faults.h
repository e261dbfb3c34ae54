// Finger-level tracking faults, applied to the true joints in the palm frame:
//  - self-occlusion (thesis 3.3.2 "meaningless finger tracking data"): a curled finger hidden
//    behind others is reported at a neighbour's place (swap), or snapped to a shape the SDK's
//    hand model prefers (curled -> extended, now and then extended -> curled);
//  - distal-phalanx jitter (thesis 4.2): short bursts of fingertip vibration.
#pragma once

#include <array>

#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/subject.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

class FingerFaults {
 public:
  FingerFaults(const HandModel& model, const SubjectParams& subject, const TrackingParams& params);

  // Corrupts `joints` (the hand in `pose`, palm frame) for this frame and advances 1/fps.
  // Returns how strongly the frame is affected by occlusion faults, 0..1 (lowers confidence).
  double apply(HandJoints& joints, const HandPose& pose, double wrist_roll_rad, Rng& rng);

  // How curled a finger is, 0 (straight) .. 1 (fist).
  static double curl(int finger, const FingerAngles& q);

 private:
  struct Occlusion {
    double start = -1.0;  // s; < 0: none active
    double duration = 0.0;
    bool swap = false;
    int neighbour = 0;
    FingerAngles snap{};  // the shape a snap reports
  };
  struct Jitter {
    double start = -1.0;
    double duration = 0.0;
    double phase = 0.0;
  };
  void maybeStart(int finger, const HandPose& pose, double wrist_roll_rad, Rng& rng);
  double blend(const Occlusion& o) const;

  const HandModel& model_;
  SubjectParams subject_;
  TrackingParams p_;
  double dt_;
  double t_ = 0.0;
  std::array<Occlusion, core::kFingerCount> occlusion_{};
  std::array<Jitter, core::kFingerCount> jitter_{};
};

}  // namespace sign_hand::sim
