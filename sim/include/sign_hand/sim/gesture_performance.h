// One subject performing one gesture once: the keyframes of gesture_library.h solved into the
// subject's own hand poses, timed, and interpolated smoothly (minimum jerk between keyframes).
//
// How a subject gestures (GestureStyle) is drawn once per subject: tempo (4-6 s a gesture),
// how far the hand closes (partial closures), how far the wrist rolls (35-50 deg). Each
// performance then varies on top of that: its own duration, keyframe timing jitter, amplitude,
// and the solver's recording-to-recording handshape variation.
#pragma once

#include <cstdint>
#include <vector>

#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/posture_solver.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/subject.h"

namespace sign_hand::sim {

struct GestureStyle {
  double duration_mean_s = 5.0;  // the subject's tempo
  double duration_sd_s = 0.25;   // performance to performance
  double duration_min_s = 4.0, duration_max_s = 6.0;
  double amplitude = 1.0;  // fraction of the shape change reached (partial closure)
  double amplitude_sd = 0.05;
  double roll_extreme_deg = 45.0;  // how far the wrist rolls at the extremes
  double roll_sd_deg = 3.0;
  double timing_jitter = 0.03;  // sd of the interior keyframes' times, fraction of duration
};

// Deterministic in (seed, subject id).
GestureStyle makeGestureStyle(const SubjectParams& subject, std::uint64_t seed);

// `base` with the forearm rolled by roll_rad about the hand direction, as facingPlacement
// applies a roll (mirrored for a left hand: + is always the little-finger edge toward the
// camera).
HandPlacement rolledPlacement(const HandPlacement& base, double roll_rad, core::HandSide side);

class GesturePerformance {
 public:
  // Draws this performance's variation from rng.
  GesturePerformance(const GestureSpec& spec, const PostureSolver& solver,
                     const SubjectParams& subject, const GestureStyle& style, Rng& rng);

  double duration() const { return duration_s_; }
  // At t seconds from the gesture's start; before 0 the first keyframe, after duration() the
  // last (the hand is still before and after the gesture).
  HandPose pose(double t) const;
  // Forearm roll, rad, including the subject's habitual offset.
  double roll(double t) const;

 private:
  // Segment index and the minimum-jerk blend within it.
  void locate(double t, int* segment, double* s) const;
  double duration_s_ = 5.0;
  double roll_offset_rad_ = 0.0;
  std::vector<double> times_;  // s, keyframe times
  std::vector<HandPose> poses_;
  std::vector<double> rolls_;  // rad
};

}  // namespace sign_hand::sim
