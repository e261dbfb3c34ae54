// The live hand simulator as a frame source (~source: simulator): a simulated signer performs
// a posture sequence at 120 frames/s, for running the whole graph with no device and no bag.
#pragma once

#include <memory>

#include <ros/node_handle.h>

#include "frame_source.h"
#include "sign_hand/ros/leap_motion_params.h"

namespace sign_hand {

std::unique_ptr<FrameSource> makeSimulatorSource(const LeapMotionNodeConfig& params);

}  // namespace sign_hand
