// The ROS wiring shared by hand_motor_node and wrist_motor_node (the logic itself is
// sign_hand::actuate::MotorChannel): one implementation in the sign_hand_ros library, and each
// node's main is a single call.
#pragma once

#include "sign_hand/actuate/serial_protocol.h"

namespace sign_hand {

// Runs a motor node for `group` until shutdown; returns the process exit code.
int runMotorNode(int argc, char** argv, const char* node_name, actuate::JointGroup group);

}  // namespace sign_hand
