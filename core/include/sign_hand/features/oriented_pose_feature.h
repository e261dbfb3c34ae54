// Posture features that see where the hand points as well as its shape (issue 10 item 3). The
// distance and palm-frame features alone cannot tell postures that differ only in orientation
// apart (index up vs. index toward the camera: the same handshape in the palm's frame).
//
// Both are 35 values:
//   [0..19]  flexion_angles_20d (flexion_angle_feature.h): joint flexion and abduction, rad;
//   [20..28] scaled_distances_9d (posture_feature.h): the thesis' nine distances / hand size;
//   [29..31] the hand direction (palm -> fingers), unit vector, and
//   [32..34] the palm normal, unit vector, both made orthonormal (the direction is taken
//            perpendicular to the normal); the palm position itself is never a value.
// They differ in the axes the two directions are expressed in:
//
// "oriented_pose_35d": the device's axes (y up out of the device, z toward the user; frame.h).
//
// "sightline_pose_35d": the axes of the line of sight. The rotation that takes the unit vector
//   device -> palm centre onto the device's +y (the shortest one, about the axis
//   line-of-sight x y) is applied to both directions, so a hand that faces the device from
//   45 deg off its axis gives the values it gives straight above the device. This is the
//   shipped default (PostureDatasetOptions::feature), and why:
//   - Thesis 4.1.2 records every posture at five positions (centre, up, down, left, right,
//     45 deg off the axis) with "the normal of the hand's palm always direct to the camera":
//     the hand turns with the line of sight, so in device axes one posture's directions move
//     by up to 45 deg with the position alone, and a live hold may be anywhere in the
//     device's cone. The simulator does what the thesis asks (placement.h's facingPlacement).
//   - Measured (h10f2, session 6): robot models trained, as the thesis' RRI set is recorded,
//     at the centre only, scored on live sessions whose holds lie anywhere in a 30 deg cone
//     (score_sessions --mode rri): device axes lose a third of the holds (66 %, the rest
//     rejected), the line-of-sight axes keep them. The tracking noise, which grows off the
//     axis (sensor_noise.h), costs the angles-only feature nothing there, so it is not the
//     noise or perspective: it is the axes.
//   - The line of sight leaves "pointing at the camera" (direction -y) what it is at every
//     position, which is the distinction the confused pairs need.
//   A pure translation of the hand (a hand moved sideways without turning to face the device)
//   changes this feature, by the angle the line of sight turned; the device-axes one does not.
//   The palm position must be finite and not at the device origin, or the values are NaN.
//
// The x components (the user's left-right) of both directions are mirrored for left hands, so
// a left hand that mirrors a right hand gives the right hand's values, as the angles do (the
// line-of-sight rotation commutes with that mirror). Missing joints or directions give
// non-finite values, which the recogniser drops.
#pragma once

#include "sign_hand/features/posture_feature.h"

namespace sign_hand::core {

class OrientedPoseFeature : public PostureFeature {
 public:
  enum class Axes { kDevice, kLineOfSight };
  using PostureFeature::compute;
  static constexpr const char* kName = "oriented_pose_35d";            // Axes::kDevice
  static constexpr const char* kSightlineName = "sightline_pose_35d";  // Axes::kLineOfSight
  static constexpr int kDimension = 35;
  static constexpr int kDirectionOffset = 29;  // hand direction x, y, z
  static constexpr int kNormalOffset = 32;     // palm normal x, y, z

  explicit OrientedPoseFeature(Axes axes = Axes::kDevice) : axes_(axes) {}
  std::string name() const override { return axes_ == Axes::kDevice ? kName : kSightlineName; }
  int dimension() const override { return kDimension; }
  void compute(const HandFrame& frame, double* out) const override;

 private:
  Axes axes_;
};

}  // namespace sign_hand::core
