// Where the hand is in the Leap device frame (frame.h: +y up out of the device, +z toward the
// user; the thesis' device faces the signer, so a hand "up, palm to the camera" points -z with
// its palm normal -y).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sign_hand/frame.h"
#include "sign_hand/sim/random.h"
#include "sign_hand/sim/subject.h"

namespace sign_hand::sim {

// The palm frame (hand_model.h) in the device frame: palm centre, and the palm frame's axes as
// columns (x hand direction, y toward the little finger of a right hand, z palm normal).
struct HandPlacement {
  core::Vec3 palm_position = core::Vec3(0.0, 0.35, 0.0);
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();

  core::Vec3 handDirection() const { return orientation.col(0); }
  core::Vec3 palmNormal() const { return orientation.col(2); }
};

// The five recording positions of thesis 4.1.2, in its order: centre, up, down, left, right.
const std::vector<std::string>& positionNames();
bool isPosition(const std::string& name);

// The hand at `distance_m` from the device origin, facing it, in a named position
// (up/down: 45 deg elevation toward -z/+z; left/right: 45 deg toward -x/+x), with the forearm
// rotated by wrist_roll_rad about the hand direction: + turns the little-finger edge of the
// hand toward the camera, for either hand (the sign is mirrored for a left hand).
// Throws std::invalid_argument naming the positions if `position` is not one of them.
HandPlacement nominalPlacement(const std::string& position, double distance_m,
                               double wrist_roll_rad, core::HandSide side = core::HandSide::kRight);

// A placement facing the device from an arbitrary direction (unit vector from the device to
// the palm), used for a session's free movement between the named positions.
HandPlacement facingPlacement(const core::Vec3& direction, double distance_m, double wrist_roll_rad,
                              core::HandSide side = core::HandSide::kRight);

// One recording's placement: the nominal one moved by the subject's habits (distance, a few
// degrees of direction and tilt), drawn from rng.
HandPlacement recordingPlacement(const std::string& position, const SubjectParams& subject,
                                 double wrist_roll_rad, Rng& rng);

// A static recording's placement turned by the subject's orientation habit
// (PlacementHabit::orientation_offset_rad, a per-recording jitter, and with
// palm_away_probability the palm turned away), about the palm centre, in the hand's own frame,
// drawn from rng. *added_roll_rad (if given) gets the roll about the hand direction it added
// (the habit's roll and the palm-away roll, with the hand's sign: as wrist_roll_rad). Returns p
// unchanged, drawing nothing, for a subject without an orientation habit (the plain sets, the
// robot).
HandPlacement withOrientationHabit(const HandPlacement& p, const SubjectParams& subject, Rng& rng,
                                   double* added_roll_rad = nullptr);

// Angle between the palm-to-device line and the device's +y axis, rad (0 at the centre).
double offAxisAngle(const core::Vec3& palm_position);

// Small rigid motion of a placement: translation (device frame) and rotation vector
// (axis * angle, device frame) applied about the palm centre.
HandPlacement perturbed(const HandPlacement& p, const core::Vec3& translation,
                        const core::Vec3& rotation);

// Blend two placements (positions linearly, orientations by slerp), s in [0, 1].
HandPlacement interpolate(const HandPlacement& a, const HandPlacement& b, double s);

}  // namespace sign_hand::sim
