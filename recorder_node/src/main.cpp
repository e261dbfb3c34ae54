// recorder: records labelled training samples from the live frame topics, the thesis' way
// (static postures §4.1, dynamic gestures §5.1-5.2), prompting the operator and appending each
// accepted sample to a frame file the training tools read. See config/recorder.yaml for every
// parameter and launch/record.launch to start it with a frame source.
#include <cstdio>

#include <ros/ros.h>

#include "recorder_node.h"
#include "sign_hand/ros/logger_services.h"

int main(int argc, char** argv) {
  // Prompts are for a person waiting to sign: show each line at once, also through a pipe.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "recorder");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  sign_hand::guardLoggerServices();  // Debian 12: ~get_loggers crashes the node (logger_services.h)
  try {
    sign_hand::RecorderNode node(nh, pnh);
    if (!node.finished()) ros::spin();
    return node.exitCode();
  } catch (const std::exception& e) {
    ROS_FATAL("recorder: %s", e.what());
    return 1;
  }
}
