// The static-posture velocity gate of thesis 4.2 / 4.5: a frame counts as a held posture only
// if the palm and every fingertip move slower than a threshold (thesis: 10 mm/s). The same
// threshold routes frames to the dynamic path (issue: dynamic gestures).
#pragma once

#include "sign_hand/frame.h"

namespace sign_hand::core {

struct StaticGate {
  double max_speed = 0.010;  // m/s (thesis: 10 mm/s)

  // true when the palm and all five fingertips are below max_speed.
  bool isStill(const HandFrame& frame) const;
  // The largest of the six speeds, m/s (for diagnostics and routing).
  static double maxSpeed(const HandFrame& frame);
};

}  // namespace sign_hand::core
