// hand_motor_node: recognised postures on /position_hand -> five finger targets (thumb..pinky,
// 0 closed, 1 open) -> the hand's servo board on ~port. All wiring is in
// ros/src/motor_node.cpp.
#include "sign_hand/ros/motor_node.h"

int main(int argc, char** argv) {
  return sign_hand::runMotorNode(argc, argv, "hand_motor_node",
                                 sign_hand::actuate::JointGroup::kHand);
}
