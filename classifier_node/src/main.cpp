// classifier_node: recognises static ASL postures in the Leap frame stream (thesis ch. 4) and
// publishes them for the motor nodes. See config/classifier.yaml for every parameter.
#include <ros/ros.h>

#include "classifier_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "classifier");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  sign_hand::ClassifierNode node(nh, pnh);
  ros::spin();
  return 0;
}
