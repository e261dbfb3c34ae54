// recorder_node's private parameters (config/recorder.yaml), for both modes, in one table read
// with one loop; the session's own checks (checkPostureSessionConfig, ...) follow. ROS-free.
#pragma once

#include <string>

#include "sign_hand/record/gesture_capture.h"
#include "sign_hand/record/posture_session.h"
#include "sign_hand/util/param_table.h"

namespace sign_hand {

struct RecorderNodeConfig {
  std::string mode = "static";  // static (postures) or dynamic (gestures)
  std::string subject;
  std::string file;
  bool exit_when_done = true;
  int queue_size = 1000;
  bool reject_multiple_hands = false;
  core::PostureSessionConfig posture;  // mode static
  core::GestureCaptureConfig gesture;  // mode dynamic

  // The prompt lists' defaults: the thesis' digits, positions and gestures.
  RecorderNodeConfig();
  // The table over this config's fields. Adding a parameter: one add() line in
  // recorder_params.cpp plus its line in config/recorder.yaml.
  core::ParamTable params();
  // Copies what both modes share (subject, validation) into the session configs.
  void deriveShared();
};

}  // namespace sign_hand
