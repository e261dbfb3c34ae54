// LEAP_HAND (LeapC, SDK 5.x) -> core::HandFrame, converting the SDK's millimetres to metres.
// This is the one unit conversion in the system (REP 103 at the message boundary).
//
// A template over the hand type so it can be unit-tested without the SDK: any struct with
// LeapC's field names (palm.position.x, digits[i].bones[b].next_joint, ...) converts.
// SDK 3.x headers hold pointers (LEAP_PALM*, LEAP_DIGIT*) instead of values; this code targets
// 5.x, where they are values.
#pragma once

#include <cmath>

#include "sign_hand/frame.h"

namespace sign_hand {

constexpr double kMillimetresToMetres = 1e-3;

template <typename LeapVector>
core::Vec3 leapPositionToMetres(const LeapVector& v) {
  return core::Vec3(v.x, v.y, v.z) * kMillimetresToMetres;
}

template <typename LeapVector>
core::Vec3 leapUnitVector(const LeapVector& v) {
  return core::Vec3(v.x, v.y, v.z);
}

// side: what the hand's type field says (the caller maps eLeapHandType to HandSide).
template <typename LeapHand>
void convertLeapHand(const LeapHand& hand, core::HandSide side, core::HandFrame& out) {
  out.valid = true;
  out.side = side;
  out.confidence = hand.confidence;
  out.palm_position = leapPositionToMetres(hand.palm.position);
  out.palm_velocity = leapPositionToMetres(hand.palm.velocity);  // mm/s -> m/s
  out.palm_normal = leapUnitVector(hand.palm.normal);
  out.hand_direction = leapUnitVector(hand.palm.direction);
  for (int i = 0; i < core::kFingerCount; ++i) {
    const auto& digit = hand.digits[i];
    core::Finger& f = out.fingers[i];
    // Joints: bones[0].prev_joint is the carpal end; each bone's next_joint is the next joint.
    f.joints[core::kCarpal] = leapPositionToMetres(digit.bones[0].prev_joint);
    for (int b = 0; b < 4; ++b) f.joints[b + 1] = leapPositionToMetres(digit.bones[b].next_joint);
    f.tip_position = f.joints[core::kTip];
    f.is_extended = digit.is_extended != 0;
    const core::Vec3 distal = f.joints[core::kTip] - f.joints[core::kDip];
    const double n = distal.norm();
    f.direction = n > 0.0 ? core::Vec3(distal / n) : core::Vec3::Zero();
  }
}

// LeapC gives no per-finger velocity; the source differentiates tip positions between
// consecutive frames of the same hand. dt <= 0 (first frame) leaves velocities at zero.
inline void differentiateTips(const core::HandFrame& previous, double dt,
                              core::HandFrame& current) {
  for (int i = 0; i < core::kFingerCount; ++i) {
    current.fingers[i].tip_velocity =
        dt > 0.0
            ? core::Vec3((current.fingers[i].tip_position - previous.fingers[i].tip_position) / dt)
            : core::Vec3::Zero();
  }
}

}  // namespace sign_hand
