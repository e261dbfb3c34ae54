// The simulator's human hand (urdf/human_hand.urdf), loaded once per test binary: the sim tests
// share it instead of each keeping its own loader.
#pragma once

#include <string>

#include "sign_hand/sim/hand_model.h"

namespace sign_hand::test {

inline const sign_hand::sim::HandModel& humanHand() {
  static const sign_hand::sim::HandModel m =
      sign_hand::sim::HandModel::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  return m;
}

}  // namespace sign_hand::test
