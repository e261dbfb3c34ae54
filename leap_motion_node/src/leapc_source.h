// The Leap Motion device through LeapC (Ultraleap Gemini, SDK 5.4 or newer). Compiled only when
// CMake's FindLeapC found the SDK (SIGN_HAND_HAVE_LEAPC); see README "Leap SDK on the lab PC".
// In the tests it is built against the LeapC test double (test/leapc_double/).
#pragma once

#include <memory>
#include <string>

#include "frame_source.h"

namespace sign_hand {

struct LeapcOptions {
  std::string preferred_hand = "any";     // "left", "right" or "any": which hand to carry
  std::string tracking_mode = "desktop";  // desktop, head_mounted, screentop; "" = the service's
  std::string device_serial;              // "" = the service's default device
  double backoff_min_s = 0.05;            // first wait after LeapPollConnection fails
  double backoff_max_s = 2.0;             // the wait doubles up to this
  double lost_frame_period_s = 0.1;       // while no device streams: an invalid frame this often
  double clock_resync_s = 1.0;            // how often the LeapC -> ROS clock offset is re-measured
};

// Returns nullptr with *error set when this build has no LeapC support, an option is wrong or
// the connection cannot be created.
std::unique_ptr<FrameSource> makeLeapcSource(const LeapcOptions& options, std::string* error);

}  // namespace sign_hand
