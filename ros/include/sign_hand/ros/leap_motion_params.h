// leap_motion_node's private parameters (config/leap_motion.yaml): the node's own and every
// frame source's, in one table read with one loop. ROS-free.
#pragma once

#include <string>

#include "sign_hand/util/param_table.h"

namespace sign_hand {

// The LeapC source's options (leap_motion_node/src/leapc_source.h).
struct LeapcOptions {
  std::string preferred_hand = "any";     // "left", "right" or "any": which hand to carry
  std::string tracking_mode = "desktop";  // desktop, head_mounted, screentop; "" = the service's
  std::string device_serial;              // "" = the service's default device
  double backoff_min_s = 0.05;            // first wait after LeapPollConnection fails
  double backoff_max_s = 2.0;             // the wait doubles up to this
  double lost_frame_period_s = 0.1;       // while no device streams: an invalid frame this often
  double clock_resync_s = 1.0;            // how often the LeapC -> ROS clock offset is re-measured
};

struct LeapMotionNodeConfig {
  std::string source = "replay";  // leapc, replay or simulator
  // replay
  std::string bag;
  std::string frame_file;
  std::string bag_topic = "/hand_data_static";
  std::string truth_topic = "/ground_truth";
  double rate = 1.0;
  bool loop = false;
  LeapcOptions leapc;
  // simulator
  std::string sim_mode = "hri";
  int sim_seed = 1;
  int sim_subject = 100;
  std::string sim_sequence;
  std::string sim_urdf;
  std::string sim_robot_urdf;
  std::string sim_poses;
  // publishing
  std::string frame_id = "leap_hands";
  bool publish_dynamic = true;
  int queue_size = 200;
  int wait_for_subscribers = 0;
  double wait_timeout = 10.0;
  double start_delay = 0.0;
  double diagnostic_period = 1.0;  // s between /diagnostics updates (diagnostic_updater reads it)
  double max_invalid_fraction = 0.5;  // /diagnostics: WARN when more of the frames are invalid

  // The table over this config's fields. Adding a parameter: one add() line in
  // leap_motion_params.cpp plus its line in config/leap_motion.yaml.
  core::ParamTable params();
};

}  // namespace sign_hand
