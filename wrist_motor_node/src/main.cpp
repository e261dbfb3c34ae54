// wrist_motor_node: recognised postures on /position_wrist -> one wrist target (0 = -45 deg,
// 0.5 = 0 deg, 1 = +45 deg) -> the wrist's servo board on ~port. All wiring is in
// motor_node.cpp (a symlink to hand_motor_node/src/motor_node.cpp).
#include "motor_node.h"

int main(int argc, char** argv) {
  return sign_hand::runMotorNode(argc, argv, "wrist_motor_node",
                                 sign_hand::core::JointGroup::kWrist);
}
