#include "sign_hand/preprocess/static_gate.h"

#include <algorithm>

namespace sign_hand::core {

double StaticGate::maxSpeed(const HandFrame& f) {
  double m = f.palm_velocity.squaredNorm();
  for (const Finger& fi : f.fingers) m = std::max(m, fi.tip_velocity.squaredNorm());
  return std::sqrt(m);
}

bool StaticGate::isStill(const HandFrame& f) const {
  const double limit = max_speed * max_speed;
  if (!(f.palm_velocity.squaredNorm() < limit)) return false;
  for (const Finger& fi : f.fingers)
    if (!(fi.tip_velocity.squaredNorm() < limit)) return false;
  return true;
}

}  // namespace sign_hand::core
