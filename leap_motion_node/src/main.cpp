// leap_motion_node: publishes Leap Motion hand frames (SI units, Leap device frame) from the
// device (LeapC), a recording (rosbag / frame file) or the hand simulator. See
// config/leap_motion.yaml for every parameter.
#include <ros/ros.h>

#include "leap_motion_node.h"
#include "sign_hand/ros/logger_services.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "leap_motion");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  sign_hand::guardLoggerServices();  // Debian 12: ~get_loggers crashes the node (logger_services.h)
  try {
    sign_hand::LeapMotionNode node(nh, pnh);
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("leap", "leap_motion: %s", e.what());
    return 1;
  }
}
