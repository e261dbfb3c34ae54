// Builds the frame source named by ~source: "leapc" (the device), "replay" (~bag or
// ~frame_file) or "simulator". Throws std::runtime_error with a message for the operator.
#pragma once

#include <memory>

#include <ros/node_handle.h>

#include "frame_source.h"
#include "sign_hand/ros/leap_motion_params.h"

namespace sign_hand {

std::unique_ptr<FrameSource> makeFrameSource(const LeapMotionNodeConfig& config);

}  // namespace sign_hand
