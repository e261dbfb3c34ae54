#include "sign_hand/sim/finger_faults.h"

#include <algorithm>
#include <cmath>

namespace sign_hand::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kThumb = static_cast<int>(core::FingerType::kThumb);
constexpr int kPinky = static_cast<int>(core::FingerType::kPinky);
constexpr double kCurledAbove = 0.3;  // curl above which a finger can hide behind others

// Hann window: a burst fades in and out instead of switching on.
double hann(double u) {
  return (u <= 0.0 || u >= 1.0) ? 0.0 : 0.5 - 0.5 * std::cos(2.0 * M_PI * u);
}

}  // namespace

FingerFaults::FingerFaults(const HandModel& model, const SubjectParams& subject,
                           const TrackingParams& params)
    : model_(model), subject_(subject), p_(params), dt_(1.0 / params.fps) {}

double FingerFaults::curl(int finger, const FingerAngles& q) {
  if (finger == kThumb) return std::clamp((q[kBase] + 0.5 * (q[kMid] + q[kEnd])) / 1.5, 0.0, 1.0);
  return std::clamp((q[kBase] + q[kMid] + q[kEnd]) / (230.0 * kDeg), 0.0, 1.0);
}

double FingerFaults::blend(const Occlusion& o) const {
  if (o.start < 0.0) return 0.0;
  const double since = t_ - o.start;
  const double until = o.start + o.duration - t_;
  return std::clamp(std::min(since, until) / p_.fault_ramp_s, 0.0, 1.0);
}

void FingerFaults::maybeStart(int f, const HandPose& pose, double roll, Rng& rng) {
  Occlusion& o = occlusion_[f];
  if (o.start >= 0.0) return;
  const double c = curl(f, pose.fingers[f]);
  const double overlap = p_.occlusion_base + p_.occlusion_roll_gain * std::abs(std::sin(roll));
  const bool curled = c > kCurledAbove;
  const double rate =
      curled ? p_.occlusion_rate_hz * c * overlap : p_.extended_snap_rate_hz * overlap;
  if (!rng.chance(rate * dt_)) return;
  o.start = t_;
  o.duration = rng.uniform(p_.occlusion_duration_min_s, p_.occlusion_duration_max_s);
  o.swap = curled && rng.chance(p_.swap_probability);
  if (f == kThumb)
    o.neighbour = 1;
  else if (f == kPinky)
    o.neighbour = kPinky - 1;
  else if (f == 1)
    o.neighbour = 2;
  else
    o.neighbour = rng.chance(0.5) ? f - 1 : f + 1;
  const FingerAngles& q = pose.fingers[f];
  if (f == kThumb)
    o.snap = curled ? FingerAngles{0.25, -0.15, 0.1, 0.1} : FingerAngles{0.6, 0.9, 0.5, 0.4};
  else if (curled)
    o.snap = {q[kSpread], rng.uniform(0.0, 0.4), rng.uniform(0.1, 0.5), 0.15};
  else
    o.snap = {q[kSpread], 1.2, 1.5, 1.0};
}

double FingerFaults::apply(HandJoints& joints, const HandPose& pose, double roll, Rng& rng) {
  t_ += dt_;
  if (!p_.enabled) return 0.0;
  const HandJoints truth = joints;
  double worst = 0.0;
  for (int f = 0; f < core::kFingerCount; ++f) {
    // Rigid printed fingers do not hide each other the way soft ones do (brief: RRI data have
    // no self-occlusion noise).
    if (!subject_.robot) maybeStart(f, pose, roll, rng);
    Occlusion& o = occlusion_[f];
    if (o.start >= 0.0 && t_ > o.start + o.duration) o.start = -1.0;
    const double w = blend(o);
    if (w > 0.0) {
      FingerJoints wrong;
      if (o.swap) {
        // The neighbour's bones, anchored a little toward the finger's own knuckle.
        const core::Vec3 shift = 0.3 * (truth[f][core::kMcp] - truth[o.neighbour][core::kMcp]);
        for (int j = 0; j < core::kJointCount; ++j) wrong[j] = truth[o.neighbour][j] + shift;
        wrong[core::kCarpal] = truth[f][core::kCarpal];
        wrong[core::kMcp] = truth[f][core::kMcp];
      } else {
        wrong = model_.forwardFinger(f, o.snap, subject_.shape);
      }
      for (int j = 0; j < core::kJointCount; ++j)
        joints[f][j] = (1.0 - w) * truth[f][j] + w * wrong[j];
      worst = std::max(worst, w);
    }

    Jitter& jt = jitter_[f];
    if (jt.start >= 0.0 && t_ > jt.start + jt.duration) jt.start = -1.0;
    if (jt.start < 0.0 && rng.chance(p_.jitter_rate_hz * dt_)) {
      jt.start = t_;
      jt.duration = rng.uniform(p_.jitter_duration_min_s, p_.jitter_duration_max_s);
      jt.phase = rng.uniform(0.0, 2.0 * M_PI);
    }
    if (jt.start >= 0.0) {
      // The distal phalanx rocks about the DIP, across its own length, mostly toward the palm.
      const core::Vec3 along = (joints[f][core::kTip] - joints[f][core::kDip]).normalized();
      core::Vec3 across = core::Vec3::UnitZ() - along * along.z();
      if (across.norm() < 1e-6) across = core::Vec3::UnitY();
      across.normalize();
      const double u = (t_ - jt.start) / jt.duration;
      const double a = p_.jitter_amplitude_m * hann(u) *
                       std::sin(2.0 * M_PI * p_.jitter_frequency_hz * (t_ - jt.start) + jt.phase);
      joints[f][core::kTip] += a * across;
      joints[f][core::kDip] += 0.25 * a * across;
    }
  }
  return worst;
}

}  // namespace sign_hand::sim
