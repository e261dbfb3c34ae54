// enrol: a new signer in a minute (issue 10 item 7). A few seconds of each posture from a
// person the base model has never seen adapt it to them; the adapted model is written beside
// the base (hri_letters.model -> hri_letters.<name>.model), never over it.
//   rosrun sign_hand enrol _name:=p01 _model:=... _file:=...   (a node: records live;
//                                                           launch/enrol.launch starts it)
//   rosrun sign_hand enrol --recording p01.csv --model hri_letters.model --name p01
//                                                          (offline, no ROS master)
#include <cstdio>

#include <ros/ros.h>

#include "enrol_cli.h"
#include "enrol_node.h"
#include "sign_hand/ros/logger_services.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // prompts are for a person waiting to sign
  if (sign_hand::wantsOfflineEnrol(argc, argv)) return sign_hand::runOfflineEnrol(argc, argv);
  ros::init(argc, argv, "enrol");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  sign_hand::guardLoggerServices();  // Debian 12: ~get_loggers crashes the node
  try {
    sign_hand::EnrolNode node(nh, pnh);
    if (!node.finished()) ros::spin();
    return node.exitCode();
  } catch (const std::exception& e) {
    ROS_FATAL("enrol: %s", e.what());
    return 1;
  }
}
