// The Leap Motion device through LeapC (Ultraleap SDK 5.x). Compiled only when CMake's
// FindLeapC found the SDK (SIGN_HAND_HAVE_LEAPC); see README "Leap SDK on the lab PC".
#pragma once

#include <memory>
#include <string>

#include "frame_source.h"

namespace sign_hand {

struct LeapcOptions {
  std::string preferred_hand = "any";  // "left", "right" or "any": which hand to carry
  double poll_timeout_s = 0.05;
};

// Returns nullptr with *error set when this build has no LeapC support or the service
// cannot be reached.
std::unique_ptr<FrameSource> makeLeapcSource(const LeapcOptions& options, std::string* error);

}  // namespace sign_hand
