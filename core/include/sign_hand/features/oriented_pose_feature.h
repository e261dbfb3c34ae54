// "oriented_pose_35d": what the hand's shape is, independent of the hand's size, and where the
// hand points, independent of where the person stands (issue 10 item 3). The distance and
// palm-frame features alone cannot tell postures that differ only in orientation apart (index
// up vs. index toward the camera: the same handshape in the palm's frame).
//
//   [0..19]  flexion_angles_20d (flexion_angle_feature.h): joint flexion and abduction, rad;
//   [20..28] scaled_distances_9d (posture_feature.h): the thesis' nine distances / hand size;
//   [29..31] the hand direction (palm -> fingers), unit vector, and
//   [32..34] the palm normal, unit vector, both made orthonormal (the direction is taken
//            perpendicular to the normal) and expressed in the device's axes: y up out of the
//            device, z toward the user (frame.h). These axes stay where they are whoever stands
//            in front of the device, and the palm position is not used, so moving the whole
//            hand (or a taller person holding it higher) leaves the feature unchanged.
//
// The x components (the user's left-right) of both directions are mirrored for left hands, so
// a left hand that mirrors a right hand gives the right hand's values, as the angles do.
// Missing joints or directions give non-finite values, which the recogniser drops.
#pragma once

#include "sign_hand/features/posture_feature.h"

namespace sign_hand::core {

class OrientedPoseFeature : public PostureFeature {
 public:
  using PostureFeature::compute;
  static constexpr const char* kName = "oriented_pose_35d";
  static constexpr int kDimension = 35;
  static constexpr int kDirectionOffset = 29;  // hand direction x, y, z
  static constexpr int kNormalOffset = 32;     // palm normal x, y, z
  std::string name() const override { return kName; }
  int dimension() const override { return kDimension; }
  void compute(const HandFrame& frame, double* out) const override;
};

}  // namespace sign_hand::core
