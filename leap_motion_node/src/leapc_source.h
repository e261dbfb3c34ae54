// The Leap Motion device through LeapC (Ultraleap Gemini, SDK 5.4 or newer). Compiled only when
// CMake's FindLeapC found the SDK (SIGN_HAND_HAVE_LEAPC); see README "Leap SDK on the lab PC".
// In the tests it is built against the LeapC test double (test/leapc_double/).
#pragma once

#include <memory>
#include <string>

#include "frame_source.h"
#include "sign_hand/ros/leap_motion_params.h"  // LeapcOptions

namespace sign_hand {

// Returns nullptr with *error set when this build has no LeapC support, an option is wrong or
// the connection cannot be created.
std::unique_ptr<FrameSource> makeLeapcSource(const LeapcOptions& options, std::string* error);

}  // namespace sign_hand
