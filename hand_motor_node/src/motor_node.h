// The ROS wiring shared by hand_motor_node and wrist_motor_node (the logic itself is
// sign_hand::core::MotorChannel). This file and motor_node.cpp live in hand_motor_node/src;
// wrist_motor_node/src holds symlinks to them, so the one implementation is compiled into both
// executables without a copy. (Its natural home is the sign_hand_ros library in ros/.)
#pragma once

#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand {

// Runs a motor node for `group` until shutdown; returns the process exit code.
int runMotorNode(int argc, char** argv, const char* node_name, core::JointGroup group);

}  // namespace sign_hand
