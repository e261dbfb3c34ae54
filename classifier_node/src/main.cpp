// classifier_node: recognises static ASL postures in the Leap frame stream (thesis ch. 4) and
// publishes them for the motor nodes. See config/classifier.yaml for every parameter.
#include <ros/ros.h>

#include <stdexcept>

#include "classifier_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "classifier");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    sign_hand::ClassifierNode node(nh, pnh);
    ros::spin();
  } catch (const std::invalid_argument& e) {  // bad parameters: fail once, by name
    ROS_FATAL_NAMED("classifier", "classifier: %s", e.what());
    return 2;
  }
  return 0;
}
