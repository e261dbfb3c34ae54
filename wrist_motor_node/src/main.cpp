// wrist_motor_node: recognised postures on /position_wrist -> one wrist target (0 = -45 deg,
// 0.5 = 0 deg, 1 = +45 deg) -> the wrist's servo board on ~port. All wiring is in
// ros/src/motor_node.cpp.
#include "sign_hand/ros/motor_node.h"

int main(int argc, char** argv) {
  return sign_hand::runMotorNode(argc, argv, "wrist_motor_node",
                                 sign_hand::actuate::JointGroup::kWrist);
}
