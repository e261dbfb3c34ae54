// The live hand simulator as a frame source (~source: simulator): a simulated signer performs
// a posture sequence at 120 frames/s, for running the whole graph with no device and no bag.
#pragma once

#include <memory>

#include <ros/node_handle.h>

#include "frame_source.h"

namespace sign_hand {

std::unique_ptr<FrameSource> makeSimulatorSource(ros::NodeHandle& pnh);

}  // namespace sign_hand
