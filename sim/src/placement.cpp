#include "sign_hand/sim/placement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace sign_hand::sim {
namespace {

const double kS = std::sqrt(0.5);

// The palm frame facing the device from straight above it: fingers -z, little finger of a
// right hand +x, palm normal -y.
Eigen::Matrix3d facingCentre() {
  Eigen::Matrix3d r;
  r.col(0) = core::Vec3(0, 0, -1);
  r.col(1) = core::Vec3(1, 0, 0);
  r.col(2) = core::Vec3(0, -1, 0);
  return r;
}

core::Vec3 positionDirection(const std::string& position) {
  if (position == "centre") return core::Vec3(0, 1, 0);
  if (position == "up") return core::Vec3(0, kS, -kS);
  if (position == "down") return core::Vec3(0, kS, kS);
  if (position == "left") return core::Vec3(-kS, kS, 0);
  if (position == "right") return core::Vec3(kS, kS, 0);
  std::string known;
  for (const auto& n : positionNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown position '" + position + "' (known: " + known + ")");
}

Eigen::Matrix3d rotationVector(const core::Vec3& v) {
  const double angle = v.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

}  // namespace

const std::vector<std::string>& positionNames() {
  static const std::vector<std::string> kNames = {"centre", "up", "down", "left", "right"};
  return kNames;
}

bool isPosition(const std::string& name) {
  for (const auto& n : positionNames())
    if (n == name) return true;
  return false;
}

HandPlacement facingPlacement(const core::Vec3& direction, double distance_m, double wrist_roll_rad,
                              core::HandSide side) {
  const core::Vec3 u = direction.normalized();
  const Eigen::Matrix3d toward =
      Eigen::Quaterniond::FromTwoVectors(core::Vec3(0, 1, 0), u).toRotationMatrix();
  const double roll = side == core::HandSide::kLeft ? -wrist_roll_rad : wrist_roll_rad;
  HandPlacement p;
  p.palm_position = distance_m * u;
  p.orientation =
      toward * facingCentre() * Eigen::AngleAxisd(roll, core::Vec3::UnitX()).toRotationMatrix();
  return p;
}

HandPlacement nominalPlacement(const std::string& position, double distance_m,
                               double wrist_roll_rad, core::HandSide side) {
  return facingPlacement(positionDirection(position), distance_m, wrist_roll_rad, side);
}

HandPlacement recordingPlacement(const std::string& position, const SubjectParams& subject,
                                 double wrist_roll_rad, Rng& rng) {
  const PlacementHabit& h = subject.placement;
  const core::Vec3 u = positionDirection(position);
  // Two directions across the line of sight to scatter the palm position on.
  const core::Vec3 a = u.unitOrthogonal();
  const core::Vec3 b = u.cross(a);
  const core::Vec3 dir =
      (u + rng.normal(0.0, h.direction_sd_rad) * a + rng.normal(0.0, h.direction_sd_rad) * b)
          .normalized();
  const double distance = rng.normal(h.distance_m, h.distance_sd_m);
  HandPlacement p = facingPlacement(dir, distance, wrist_roll_rad, subject.side);
  const core::Vec3 tilt(rng.normal(0.0, h.orientation_sd_rad),
                        rng.normal(0.0, h.orientation_sd_rad),
                        rng.normal(0.0, h.orientation_sd_rad));
  return perturbed(p, core::Vec3::Zero(), tilt);
}

HandPlacement withOrientationHabit(const HandPlacement& p, const SubjectParams& subject, Rng& rng,
                                   double* added_roll_rad) {
  if (added_roll_rad) *added_roll_rad = 0.0;
  const PlacementHabit& h = subject.placement;
  if (!h.hasOrientationHabit()) return p;
  core::Vec3 turn = h.orientation_offset_rad;  // yaw, pitch, roll
  for (int i = 0; i < 3; ++i) turn[i] += rng.normal(0.0, h.orientation_jitter_sd_rad);
  if (rng.chance(h.palm_away_probability)) turn[2] += h.palm_away_roll_rad;
  const double mirror = subject.side == core::HandSide::kLeft ? -1.0 : 1.0;
  // The palm frame's axes (x hand direction, y side, z normal): roll about x, pitch about y,
  // yaw about z, in the hand's frame, so the habit is the same turn at every position.
  const Eigen::Matrix3d local = (Eigen::AngleAxisd(mirror * turn[0], core::Vec3::UnitZ()) *
                                 Eigen::AngleAxisd(turn[1], core::Vec3::UnitY()) *
                                 Eigen::AngleAxisd(mirror * turn[2], core::Vec3::UnitX()))
                                    .toRotationMatrix();
  HandPlacement out = p;
  out.orientation = p.orientation * local;
  if (added_roll_rad) *added_roll_rad = turn[2];
  return out;
}

double offAxisAngle(const core::Vec3& palm_position) {
  const double n = palm_position.norm();
  if (n < 1e-9) return 0.0;
  return std::acos(std::clamp(palm_position.y() / n, -1.0, 1.0));
}

HandPlacement perturbed(const HandPlacement& p, const core::Vec3& translation,
                        const core::Vec3& rotation) {
  HandPlacement out;
  out.palm_position = p.palm_position + translation;
  out.orientation = rotationVector(rotation) * p.orientation;
  return out;
}

HandPlacement interpolate(const HandPlacement& a, const HandPlacement& b, double s) {
  HandPlacement out;
  out.palm_position = (1.0 - s) * a.palm_position + s * b.palm_position;
  const Eigen::Quaterniond qa(a.orientation), qb(b.orientation);
  out.orientation = qa.slerp(s, qb).toRotationMatrix();
  return out;
}

}  // namespace sign_hand::sim
