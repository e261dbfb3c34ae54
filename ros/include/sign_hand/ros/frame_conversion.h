// Conversions between sign_hand messages and the core's types. Both sides are SI: the only
// unit conversion in the system (Leap millimetres -> metres) happens in the LeapC source.
//
// Naming: sign_hand::HandFrame is the message, sign_hand::core::HandFrame the core's model.
#pragma once

#include <string>

#include <ros/time.h>

#include "sign_hand/HandFrame.h"
#include "sign_hand/frame.h"

namespace sign_hand {

// msg -> core. The core stamp is the message's header stamp in seconds.
void fromMsg(const sign_hand::HandFrame& msg, core::HandFrame& out);
core::HandFrame fromMsg(const sign_hand::HandFrame& msg);

// core -> msg. header.stamp comes from the core stamp; frame_id is the caller's.
void toMsg(const core::HandFrame& frame, const std::string& frame_id, sign_hand::HandFrame& out);
sign_hand::HandFrame toMsg(const core::HandFrame& frame, const std::string& frame_id);

}  // namespace sign_hand
