#include "sign_hand/sim/posture_solver.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace sign_hand::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kThumb = static_cast<int>(core::FingerType::kThumb);
constexpr int kIndex = static_cast<int>(core::FingerType::kIndex);
constexpr int kMiddle = static_cast<int>(core::FingerType::kMiddle);
constexpr int kRing = static_cast<int>(core::FingerType::kRing);
constexpr int kPinky = static_cast<int>(core::FingerType::kPinky);

// Above this much MCP + PIP flexion a target counts as a curled finger (curl_gain applies)
// rather than an extended one (habitual flexion applies).
constexpr double kCurledThreshold = 60.0 * kDeg;

double flexion(const FingerAngles& q) { return q[kBase] + q[kMid]; }

// Adds flexion to a finger that an enslaving neighbour drags along, split between MCP and PIP
// as the shared flexor tendons do.
void dragAlong(FingerAngles& q, double target_flexion, double dip_ratio) {
  const double extra = target_flexion - flexion(q);
  if (extra <= 0.0) return;
  q[kBase] += 0.6 * extra;
  q[kMid] += 0.4 * extra;
  q[kEnd] = std::max(q[kEnd], dip_ratio * q[kMid]);
}

}  // namespace

FingerAngles PostureSolver::limited(int finger, FingerAngles q, const SubjectParams& s) const {
  q = model_.clamp(finger, q);
  if (finger == kThumb) {
    q[kSpread] = std::min(q[kSpread], s.thumb_cmc_abduction_max_rad);
    q[kBase] = std::min(q[kBase], s.thumb_cmc_flexion_max_rad);
  } else {
    for (int d = kBase; d <= kEnd; ++d) q[d] = std::min(q[d], s.finger_flexion_max_rad);
    if (s.robot) q[kSpread] = 0.0;  // the printed fingers have no abduction joint
  }
  return q;
}

HandPose PostureSolver::solve(const PostureSpec& spec, const SubjectParams& subject,
                              Rng* rng) const {
  const PostureStyle& st = subject.style;
  const PostureHabit habit = postureHabit(st, spec.label);
  HandPose pose;
  for (int i = 0; i < 4; ++i) {
    const int f = i + 1;
    const FingerTarget& t = spec.fingers[i];
    FingerAngles& q = pose.fingers[f];
    q[kSpread] = t.spread_deg * kDeg * st.spread_gain;
    q[kBase] = t.mcp_deg * kDeg;
    q[kMid] = t.pip_deg * kDeg;
    const bool curled = q[kBase] + q[kMid] > kCurledThreshold;
    if (curled) {
      q[kBase] *= st.curl_gain;
      q[kMid] *= st.curl_gain;
    } else {
      q[kBase] += st.flex_offset_rad[f];
      q[kMid] += 0.5 * st.flex_offset_rad[f];
    }
    q[kEnd] = std::isnan(t.dip_deg) ? st.dip_ratio * q[kMid]
                                    : t.dip_deg * kDeg * (curled ? st.curl_gain : 1.0);
    // The signer's own version of this handshape (all zero without posture habits).
    for (int d = kBase; d <= kEnd; ++d) q[d] *= 1.0 + habit.closure;
    q[kBase] += habit.flex_rad[f];
    q[kMid] += 0.5 * habit.flex_rad[f];
    q[kSpread] += habit.spread_rad[f];
  }

  // Enslaving acts on what the signer meant to do, so read the flexions before applying any.
  const double flex_middle = flexion(pose.fingers[kMiddle]);
  const double flex_ring = flexion(pose.fingers[kRing]);
  const double flex_pinky = flexion(pose.fingers[kPinky]);
  dragAlong(pose.fingers[kRing], st.ring_coupling * std::max(flex_middle, flex_pinky),
            st.dip_ratio);
  dragAlong(pose.fingers[kPinky], st.pinky_coupling * flex_ring, st.dip_ratio);
  dragAlong(pose.fingers[kMiddle], st.middle_coupling * flex_ring, st.dip_ratio);

  if (rng) {
    for (int f = kIndex; f <= kPinky; ++f) {
      FingerAngles& q = pose.fingers[f];
      q[kSpread] += rng->normal(0.0, 0.5 * st.repeat_sd_rad);
      for (int d = kBase; d <= kEnd; ++d) q[d] += rng->normal(0.0, st.repeat_sd_rad);
    }
  }
  for (int f = kIndex; f <= kPinky; ++f) pose.fingers[f] = limited(f, pose.fingers[f], subject);

  const ThumbTarget& th = spec.thumb;
  FingerAngles start;
  for (int d = 0; d < kDofCount; ++d) start[d] = th.angles_deg[d] * kDeg + habit.thumb_rad[d];
  if (th.goal == ThumbTarget::Goal::kAngles) {
    start[kSpread] += st.thumb_angle_offset_rad;
    start[kBase] += st.thumb_angle_offset_rad;
    if (rng)
      for (double& a : start) a += rng->normal(0.0, st.repeat_sd_rad);
    pose.fingers[kThumb] = limited(kThumb, start, subject);
  } else {
    const FingerJoints j = model_.forwardFinger(th.finger, pose.fingers[th.finger], subject.shape);
    const int next = std::min(th.joint + 1, static_cast<int>(core::kTip));
    core::Vec3 target = j[th.joint] + th.along * (j[next] - j[th.joint]);
    target += subject.shape.scale * (th.offset_m + st.thumb_reach_offset_m + habit.thumb_reach_m);
    if (rng)
      for (int a = 0; a < 3; ++a) target[a] += rng->normal(0.0, 0.0015);
    pose.fingers[kThumb] = reach(target, start, subject);
  }
  return pose;
}

FingerAngles PostureSolver::reach(const core::Vec3& target, const FingerAngles& start,
                                  const SubjectParams& subject) const {
  using Vec4 = Eigen::Matrix<double, 4, 1>;
  const FingerAngles q0 = limited(kThumb, start, subject);
  FingerAngles q = q0;
  const double w2 = ik_.rest_weight_m_per_rad * ik_.rest_weight_m_per_rad;
  auto tip = [&](const FingerAngles& a) {
    return model_.forwardFinger(kThumb, a, subject.shape)[core::kTip];
  };
  for (int it = 0; it < ik_.max_iterations; ++it) {
    const core::Vec3 p = tip(q);
    const core::Vec3 e = target - p;
    if (e.norm() < ik_.tolerance_m) break;
    Eigen::Matrix<double, 3, 4> jac;
    for (int d = 0; d < kDofCount; ++d) {
      FingerAngles qh = q;
      constexpr double h = 1e-6;
      qh[d] += h;
      jac.col(d) = (tip(qh) - p) / h;
    }
    Vec4 rest;
    for (int d = 0; d < kDofCount; ++d) rest[d] = q0[d] - q[d];
    const Eigen::Matrix4d a =
        jac.transpose() * jac + (w2 + ik_.damping) * Eigen::Matrix4d::Identity();
    const Vec4 dq = a.ldlt().solve(jac.transpose() * e + w2 * rest);
    FingerAngles next = q;
    for (int d = 0; d < kDofCount; ++d) next[d] += dq[d];
    next = limited(kThumb, next, subject);
    if (next == q) break;  // pinned at the limits: the nearest reachable pose
    q = next;
  }
  return q;
}

double PostureSolver::wristRoll(const PostureSpec& spec, const SubjectParams& subject,
                                Rng* rng) const {
  const double lo = spec.wrist_roll_min_deg * kDeg;
  const double hi = spec.wrist_roll_max_deg * kDeg;
  double roll =
      (rng ? rng->uniform(lo, hi) : 0.5 * (lo + hi)) + subject.style.wrist_roll_offset_rad;
  if (subject.robot) roll = std::clamp(roll, -45.0 * kDeg, 45.0 * kDeg);  // thesis 3.1.1
  return roll;
}

}  // namespace sign_hand::sim
