// classifier_node: recognises static ASL postures in the Leap frame stream (thesis ch. 4) and
// publishes them for the motor nodes. See config/classifier.yaml for every parameter.
#include <ros/ros.h>

#include <stdexcept>

#include "classifier_node.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/ros/logger_services.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "classifier");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  sign_hand::guardLoggerServices();  // Debian 12: ~get_loggers crashes the node (logger_services.h)
  // The model reader's notes (a version 1 file without a body CRC) in the node's log.
  sign_hand::core::setModelFileNoteSink(
      [](const std::string& note) { ROS_INFO("classifier: note: %s", note.c_str()); });
  try {
    sign_hand::ClassifierNode node(nh, pnh);
    ros::spin();
  } catch (const std::invalid_argument& e) {  // bad parameters: fail once, by name
    ROS_FATAL_NAMED("classifier", "classifier: %s", e.what());
    return 2;
  }
  return 0;
}
