#include "sign_hand/sim/leap_simulator.h"

#include <algorithm>
#include <cmath>

namespace sign_hand::sim {
namespace {

constexpr int kThumb = static_cast<int>(core::FingerType::kThumb);
constexpr int kIndex = static_cast<int>(core::FingerType::kIndex);
constexpr double kConfidenceRecoveryS = 0.25;

double angleBetween(const core::Vec3& a, const core::Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-12 || nb < 1e-12) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

core::Vec3 unit(const core::Vec3& v) {
  const double n = v.norm();
  return n > 1e-12 ? core::Vec3(v / n) : core::Vec3(0, 0, -1);
}

}  // namespace

LeapSimulator::LeapSimulator(const HandModel& model, const SubjectParams& subject,
                             const TrackingParams& params, std::uint64_t seed, double start_stamp_s,
                             std::int64_t first_frame_id)
    : model_(model),
      subject_(subject),
      params_(params),
      rng_(Rng::derive(seed, "leap:" + subject.id)),
      motion_(params_, rng_),
      faults_(model, subject_, params_),
      noise_(params_, rng_),
      dropouts_(params_),
      flip_rng_(Rng::derive(seed, "hand_type_flip:" + subject.id)),
      guess_rng_(Rng::derive(seed, "occlusion_guess:" + subject.id)),
      guesses_(model, subject_, params_),
      start_stamp_(start_stamp_s),
      first_frame_id_(first_frame_id) {}

void LeapSimulator::beginRecording(int frames) {
  dropouts_.beginRecording(frames, rng_);
  have_previous_ = false;
}

void LeapSimulator::idle(double seconds) {
  frames_ += std::max<std::int64_t>(0, std::llround(seconds * params_.fps));
  have_previous_ = false;
  valid_run_ = 0;
}

core::HandFrame LeapSimulator::step(const HandPose& pose, const HandPlacement& placement,
                                    double wrist_roll) {
  // Every stage runs on every frame, dropped or not, so a dropout does not shift the random
  // streams of the frames after it.
  HandJoints joints = model_.forward(pose, subject_.shape);
  const int guessed = guesses_.apply(joints, pose, wrist_roll, guess_rng_);
  const double occlusion = faults_.apply(joints, pose, wrist_roll, rng_);
  const HandPlacement now = motion_.next(placement, rng_);
  // A left hand is the right hand mirrored across its own long axis.
  const double mirror = subject_.side == core::HandSide::kLeft ? -1.0 : 1.0;
  for (auto& finger : joints)
    for (core::Vec3& j : finger)
      j = now.palm_position + now.orientation * core::Vec3(j.x(), mirror * j.y(), j.z());
  core::Vec3 palm = now.palm_position;
  noise_.apply(joints, palm, rng_);
  joints[kThumb][core::kCarpal] =
      joints[kThumb][core::kMcp];  // zero-length metacarpal, as the SDK has it
  const bool dropped = dropouts_.next(rng_);
  bool flipped = false;
  if (params_.enabled && params_.hand_type_flips) {
    if (flip_remaining_ == 0 && flip_rng_.chance(params_.flip_rate_hz / params_.fps))
      flip_remaining_ = std::max<int>(
          1, static_cast<int>(std::lround(
                 flip_rng_.uniform(params_.flip_duration_min_s, params_.flip_duration_max_s) *
                 params_.fps)));
    if (flip_remaining_ > 0) {
      --flip_remaining_;
      flipped = true;
    }
  }

  core::HandFrame frame;
  if (dropped) {
    frame.valid = false;
    have_previous_ = false;
    valid_run_ = 0;
  } else {
    frame = render(joints, now, palm, occlusion);
    estimateVelocities(frame);
    guessed_fingers_ += guessed;
    if (flipped) {
      // The other hand's model fitted to the same image (tracking_params.h): same joints,
      // the palm turned over, the other hand type.
      frame.side =
          frame.side == core::HandSide::kLeft ? core::HandSide::kRight : core::HandSide::kLeft;
      frame.palm_normal = -frame.palm_normal;
      ++flipped_frames_;
    }
  }
  frame.frame_id = nextFrameId();
  frame.stamp = nextStamp();
  ++frames_;
  return frame;
}

core::HandFrame LeapSimulator::render(const HandJoints& joints, const HandPlacement& placement,
                                      const core::Vec3& palm, double occlusion) {
  core::HandFrame f;
  f.valid = true;
  f.side = subject_.side;
  f.hands_in_view = 1;
  f.palm_position = palm;
  f.palm_normal = placement.palmNormal();
  f.hand_direction = placement.handDirection();

  const double mirror = subject_.side == core::HandSide::kLeft ? -1.0 : 1.0;
  auto local = [&](const core::Vec3& p) {
    core::Vec3 l = placement.orientation.transpose() * (p - placement.palm_position);
    l.y() *= mirror;
    return l;
  };
  const double max_bend = params_.extended_max_bend_deg * M_PI / 180.0;
  for (int i = 0; i < core::kFingerCount; ++i) {
    core::Finger& fi = f.fingers[i];
    const FingerJoints& j = joints[i];
    fi.joints = j;
    fi.tip_position = j[core::kTip];
    fi.direction = unit(j[core::kTip] - j[core::kDip]);
    if (i == kThumb) {
      // The SDK calls the thumb extended when it stands out beyond the index knuckle.
      const double out = local(joints[kIndex][core::kMcp]).y() - local(j[core::kTip]).y();
      fi.is_extended = out > 0.015 * subject_.shape.scale;
    } else {
      fi.is_extended =
          angleBetween(j[core::kMcp] - j[core::kCarpal], j[core::kTip] - j[core::kMcp]) < max_bend;
    }
  }

  ++valid_run_;
  if (!params_.enabled) {
    f.confidence = 1.0;
    return f;
  }
  const double off = offAxisAngle(palm) / (M_PI / 4.0);
  const double far = std::max(0.0, palm.norm() / params_.reference_distance_m - 1.0);
  double c = 1.0 - 0.25 * off * off - 0.5 * far - 0.35 * occlusion;
  c *= std::min(1.0, valid_run_ / (kConfidenceRecoveryS * params_.fps));
  f.confidence = std::clamp(c + rng_.normal(0.0, params_.confidence_noise_sd), 0.05, 1.0);
  return f;
}

void LeapSimulator::estimateVelocities(core::HandFrame& f) {
  if (!have_previous_) {
    // A hand that just appeared has no history: the SDK reports it at rest.
    have_previous_ = true;
    previous_ = f;
    return;
  }
  const double dt = 1.0 / params_.fps;
  const double alpha = params_.enabled ? dt / (params_.velocity_smoothing_s + dt) : 1.0;
  auto filtered = [&](const core::Vec3& now, const core::Vec3& before, const core::Vec3& last_v) {
    return core::Vec3(last_v + alpha * ((now - before) / dt - last_v));
  };
  f.palm_velocity = filtered(f.palm_position, previous_.palm_position, previous_.palm_velocity);
  for (int i = 0; i < core::kFingerCount; ++i)
    f.fingers[i].tip_velocity =
        filtered(f.fingers[i].tip_position, previous_.fingers[i].tip_position,
                 previous_.fingers[i].tip_velocity);
  previous_ = f;
}

}  // namespace sign_hand::sim
