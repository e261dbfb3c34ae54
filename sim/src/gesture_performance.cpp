#include "sign_hand/sim/gesture_performance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "sign_hand/sim/pose_interpolation.h"

namespace sign_hand::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

}  // namespace

HandPlacement rolledPlacement(const HandPlacement& base, double roll_rad, core::HandSide side) {
  HandPlacement p = base;
  const double r = side == core::HandSide::kLeft ? -roll_rad : roll_rad;
  p.orientation = base.orientation * Eigen::AngleAxisd(r, core::Vec3::UnitX()).toRotationMatrix();
  return p;
}

GestureStyle makeGestureStyle(const SubjectParams& subject, std::uint64_t seed) {
  Rng rng = Rng::derive(seed, "gesture_style:" + subject.id);
  GestureStyle s;
  s.duration_mean_s = rng.uniform(4.6, 5.8);
  // Partial closures: some signers barely finish a shape change, most nearly do.
  s.amplitude = rng.uniform(0.78, 1.0);
  s.roll_extreme_deg = rng.uniform(35.0, 50.0);
  s.timing_jitter = rng.uniform(0.02, 0.045);
  return s;
}

GesturePerformance::GesturePerformance(const GestureSpec& spec, const PostureSolver& solver,
                                       const SubjectParams& subject, const GestureStyle& style,
                                       Rng& rng) {
  duration_s_ = std::clamp(rng.normal(style.duration_mean_s, style.duration_sd_s),
                           style.duration_min_s, style.duration_max_s);
  const double amplitude = std::clamp(rng.normal(style.amplitude, style.amplitude_sd), 0.6, 1.0);
  const double roll_scale =
      std::clamp(rng.normal(style.roll_extreme_deg, style.roll_sd_deg), 30.0, 55.0) / 45.0;
  roll_offset_rad_ = subject.style.wrist_roll_offset_rad;

  const std::size_t n = spec.keys.size();
  // Interior keyframes move in time, never past their neighbours (a gap of at least 5 %).
  std::vector<double> at(n);
  for (std::size_t k = 0; k < n; ++k) at[k] = spec.keys[k].at;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double lo = at[k - 1] + 0.05, hi = spec.keys[k + 1].at - 0.05;
    at[k] = std::clamp(at[k] + rng.normal(0.0, style.timing_jitter), lo, std::max(lo, hi));
  }
  const HandPose start = solver.solve(gestureHandshape(spec.keys.front().shape), subject, &rng);
  for (std::size_t k = 0; k < n; ++k) {
    times_.push_back(at[k] * duration_s_);
    HandPose p = k == 0 ? start : solver.solve(gestureHandshape(spec.keys[k].shape), subject, &rng);
    // Shape changes stop short of the target by the performance's amplitude.
    if (!spec.rotation && k > 0 && k + 1 < n) p = blendPoses(start, p, amplitude);
    poses_.push_back(p);
    rolls_.push_back(spec.keys[k].roll_deg * kDeg * roll_scale);
  }
}

void GesturePerformance::locate(double t, int* segment, double* s) const {
  const int last = static_cast<int>(times_.size()) - 1;
  if (t <= times_.front()) {
    *segment = 0;
    *s = 0.0;
    return;
  }
  if (t >= times_.back()) {
    *segment = last - 1;
    *s = 1.0;
    return;
  }
  int k = 0;
  while (k + 1 < last && t >= times_[k + 1]) ++k;
  *segment = k;
  *s = minimumJerk((t - times_[k]) / (times_[k + 1] - times_[k]));
}

HandPose GesturePerformance::pose(double t) const {
  int k = 0;
  double s = 0.0;
  locate(t, &k, &s);
  return blendPoses(poses_[k], poses_[k + 1], s);
}

double GesturePerformance::roll(double t) const {
  int k = 0;
  double s = 0.0;
  locate(t, &k, &s);
  return roll_offset_rad_ + (1.0 - s) * rolls_[k] + s * rolls_[k + 1];
}

}  // namespace sign_hand::sim
