// "flexion_angles_20d": a posture feature made of joint angles in the palm's frame, which,
// unlike the thesis' millimetre distances, does not change with the size of the hand (nor
// with where the hand is or how it is turned): a child's "7" gives the adult's angles.
//
// Per long finger (index, middle, ring, pinky; 4 values each):
//   MCP, PIP and DIP flexion: the angle between consecutive bones (metacarpal -> proximal,
//   proximal -> intermediate, intermediate -> distal), 0 for a straight finger;
//   abduction: the signed angle, about the palm normal, from the metacarpal to the proximal
//   bone, both projected onto the palm plane (spread sideways).
// Thumb (4 values): MCP and IP flexion (proximal -> intermediate, intermediate -> distal; the
//   thumb's metacarpal has zero length in the Leap model); abduction: the signed angle, about
//   the palm normal, from the hand direction to the thumb's proximal bone projected onto the
//   palm plane; elevation: the proximal bone's angle out of the palm plane (toward the
//   normal positive).
// Order: thumb (MCP, IP, abduction, elevation), then index .. pinky (MCP, PIP, DIP, abduction).
// Radians. Signed angles are mirrored for left hands, so a left and a right hand in the same
// posture give the same values. Missing joints (zero-length bones) give non-finite values,
// which the recogniser drops as no posture.
#pragma once

#include "sign_hand/features/posture_feature.h"

namespace sign_hand::core {

class FlexionAngleFeature : public PostureFeature {
 public:
  using PostureFeature::compute;
  static constexpr const char* kName = "flexion_angles_20d";
  static constexpr int kDimension = 20;
  std::string name() const override { return kName; }
  int dimension() const override { return kDimension; }
  void compute(const HandFrame& frame, double* out) const override;
};

}  // namespace sign_hand::core
