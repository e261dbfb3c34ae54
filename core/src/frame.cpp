#include "sign_hand/frame.h"

namespace sign_hand::core {

const char* fingerName(int finger) {
  static const char* const kNames[kFingerCount] = {"thumb", "index", "middle", "ring", "pinky"};
  return (finger >= 0 && finger < kFingerCount) ? kNames[finger] : "unknown";
}

const char* handSideName(HandSide side) {
  switch (side) {
    case HandSide::kLeft:
      return "left";
    case HandSide::kRight:
      return "right";
    default:
      return "unknown";
  }
}

}  // namespace sign_hand::core
