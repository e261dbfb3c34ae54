// A synthetic hand frame for the posture-feature tests: known joint angles, and the same hand
// scaled, turned and moved.
#pragma once

#include <Eigen/Geometry>

#include "sign_hand/frame.h"

namespace sign_hand::core::test {

inline constexpr double kPi = 3.14159265358979323846;

// A right hand, palm facing -y, fingers along -z, thumb toward -x: the long fingers bent at
// MCP by `mcp` (about the hand's side axis), the index bent 90 degrees at its PIP, the
// pinky spread sideways by 10 degrees; the thumb out at 40 degrees in the palm plane.
inline HandFrame hand(double mcp = 0.3) {
  HandFrame f;
  f.valid = true;
  f.side = HandSide::kRight;
  f.palm_position = Vec3(0, 0.3, 0);
  f.palm_normal = Vec3(0, -1, 0);
  f.hand_direction = Vec3(0, 0, -1);
  const double lengths[4] = {0.06, 0.04, 0.025, 0.02};
  for (int i = 1; i < kFingerCount; ++i) {
    auto& j = f.fingers[i].joints;
    j[0] = Vec3(0.02 * (i - 2.5), 0.3, 0.02);
    Vec3 dir(0, 0, -1);
    j[1] = j[0] + dir * lengths[0];
    // Flex toward the palm (the -y side) by mcp; spread the pinky about the normal.
    const Vec3 side(1, 0, 0);
    dir = Eigen::AngleAxisd(-mcp, side) * dir;
    if (i == 4) dir = Eigen::AngleAxisd(0.1745, Vec3(0, -1, 0)) * dir;
    j[2] = j[1] + dir * lengths[1];
    if (i == 1) dir = Eigen::AngleAxisd(-kPi / 2, side) * dir;
    j[3] = j[2] + dir * lengths[2];
    j[4] = j[3] + dir * lengths[3];
    f.fingers[i].tip_position = j[4];
  }
  auto& t = f.fingers[0].joints;
  t[0] = t[1] = Vec3(-0.03, 0.3, 0.0);
  const Vec3 tdir = Eigen::AngleAxisd(0.6981, Vec3(0, -1, 0)) * Vec3(0, 0, -1);
  t[2] = t[1] + tdir * 0.04;
  t[3] = t[2] + tdir * 0.03;
  t[4] = t[3] + tdir * 0.025;
  f.fingers[0].tip_position = t[4];
  return f;
}

// The same hand scaled about the origin and moved (every position; directions unchanged).
inline HandFrame transformed(const HandFrame& in, double scale, const Eigen::Matrix3d& rotation,
                             const Vec3& shift) {
  HandFrame f = in;
  auto map = [&](const Vec3& p) { return Vec3(rotation * (p * scale) + shift); };
  f.palm_position = map(in.palm_position);
  f.palm_normal = rotation * in.palm_normal;
  f.hand_direction = rotation * in.hand_direction;
  for (int i = 0; i < kFingerCount; ++i) {
    f.fingers[i].tip_position = map(in.fingers[i].tip_position);
    for (int b = 0; b < kJointCount; ++b) f.fingers[i].joints[b] = map(in.fingers[i].joints[b]);
  }
  return f;
}

}  // namespace sign_hand::core::test
