// Synthetic Leap frames for the recorder tests: a hand held up, palm to the camera, every
// field usable, with knobs for what the recorder must notice (invalid, moving, a finger that
// bends over time).
#pragma once

#include <cmath>

#include "sign_hand/frame.h"

namespace sign_hand::core::test {

// A usable, still frame at 120 fps: frame id `id`, stamp t0 + id / 120 s.
inline HandFrame stillFrame(std::int64_t id, double t0 = 100.0) {
  HandFrame f;
  f.frame_id = id;
  f.stamp = t0 + static_cast<double>(id) / 120.0;
  f.valid = true;
  f.side = HandSide::kRight;
  f.hands_in_view = 1;
  f.confidence = 0.9;
  f.palm_position = Vec3(0.0, 0.35, 0.0);
  f.palm_velocity = Vec3(0.001, 0.0, 0.0);
  f.palm_normal = Vec3(0, -1, 0);
  f.hand_direction = Vec3(0, 0, -1);
  for (int i = 0; i < kFingerCount; ++i) {
    Finger& fi = f.fingers[i];
    fi.tip_position = Vec3(0.02 * (i - 2), 0.36, -0.09);
    fi.tip_velocity = Vec3(0, 0.002, 0);
    fi.direction = Vec3(0, 0, -1);
    fi.is_extended = true;
    for (int j = 0; j < kJointCount; ++j) fi.joints[j] = Vec3(0.02 * (i - 2), 0.35, -0.02 * j);
  }
  return f;
}

// The device saw no hand: as the Leap reports it, all vectors zero.
inline HandFrame invalidFrame(std::int64_t id, double t0 = 100.0) {
  HandFrame f;
  f.frame_id = id;
  f.stamp = t0 + static_cast<double>(id) / 120.0;
  return f;
}

// Usable, but a fingertip moves at 50 mm/s: fails the 10 mm/s gate.
inline HandFrame movingFrame(std::int64_t id, double t0 = 100.0) {
  HandFrame f = stillFrame(id, t0);
  f.fingers[1].tip_velocity = Vec3(0.0, 0.05, 0.0);
  return f;
}

// Usable, with the index and middle distal phalanges bent by `angle_rad` (a gesture's motion
// as the 21-D gesture feature sees it).
inline HandFrame bentFrame(std::int64_t id, double angle_rad, double t0 = 100.0) {
  HandFrame f = stillFrame(id, t0);
  for (int i : {1, 2})
    f.fingers[i].direction = Vec3(0.0, -std::sin(angle_rad), -std::cos(angle_rad));
  return f;
}

}  // namespace sign_hand::core::test
