#include "sign_hand/preprocess/frame_average.h"

namespace sign_hand::core {
namespace {

Vec3 normalised(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : v;
}

}  // namespace

namespace detail {

void zeroAccumulators(HandFrame& out) {
  out.palm_position.setZero();
  out.palm_velocity.setZero();
  out.palm_normal.setZero();
  out.hand_direction.setZero();
  for (Finger& fi : out.fingers) {
    fi.tip_position.setZero();
    fi.tip_velocity.setZero();
    fi.direction.setZero();
    for (Vec3& j : fi.joints) j.setZero();
  }
}

void accumulate(HandFrame& out, const HandFrame& f) {
  out.palm_position += f.palm_position;
  out.palm_velocity += f.palm_velocity;
  out.palm_normal += f.palm_normal;
  out.hand_direction += f.hand_direction;
  for (int i = 0; i < kFingerCount; ++i) {
    Finger& o = out.fingers[i];
    const Finger& s = f.fingers[i];
    o.tip_position += s.tip_position;
    o.tip_velocity += s.tip_velocity;
    o.direction += s.direction;
    for (int j = 0; j < kJointCount; ++j) o.joints[j] += s.joints[j];
  }
}

void finishAverage(HandFrame& out, std::size_t count) {
  const double inv = 1.0 / static_cast<double>(count);
  out.palm_position *= inv;
  out.palm_velocity *= inv;
  out.palm_normal = normalised(out.palm_normal);
  out.hand_direction = normalised(out.hand_direction);
  for (Finger& fi : out.fingers) {
    fi.tip_position *= inv;
    fi.tip_velocity *= inv;
    fi.direction = normalised(fi.direction);
    for (Vec3& j : fi.joints) j *= inv;
  }
}

}  // namespace detail

std::optional<HandFrame> BlockAverager::add(const HandFrame& frame) {
  buffer_.push_back(frame);
  if (buffer_.size() < block_) return std::nullopt;
  HandFrame avg = averageFrames(buffer_.begin(), buffer_.end());
  buffer_.clear();
  return avg;
}

std::optional<HandFrame> SlidingAverager::add(const HandFrame& frame) {
  frames_.push_back(frame);
  if (window_s_ <= 0.0) {
    while (frames_.size() > 1) frames_.pop_front();
    return frames_.front();
  }
  if (frames_.size() < 2) return std::nullopt;  // one frame: its interval is not known yet
  // A microsecond of tolerance: stamps are sums of frame periods.
  constexpr double kTolerance = 1e-6;
  const double newest = frames_.back().stamp;
  const double interval =
      (newest - frames_.front().stamp) / static_cast<double>(frames_.size() - 1);
  const bool full = newest - frames_.front().stamp + interval >= window_s_ - kTolerance;
  // Drop the oldest frames the window does not need to cover window_s.
  while (frames_.size() >= 2 && newest - frames_[1].stamp + interval >= window_s_ - kTolerance)
    frames_.pop_front();
  if (!full) return std::nullopt;
  // Averaged afresh each time: a window is a few tens of frames, and a running sum would
  // drift over a long session.
  return averageFrames(frames_.begin(), frames_.end());
}

void SlidingAverager::reset() { frames_.clear(); }

}  // namespace sign_hand::core
