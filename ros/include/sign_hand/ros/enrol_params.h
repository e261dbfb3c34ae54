// enrol's private parameters (config/enrol.yaml) in one table read with one loop: the
// recording session (a few seconds of each posture, core/record/posture_session.h) and the
// adaptation (eval/enrolment.h). ROS-free.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/record/posture_session.h"
#include "sign_hand/util/param_table.h"

namespace sign_hand {

struct EnrolNodeConfig {
  std::string name;   // the signer: names the adapted model (<model>.<name>.model)
  std::string model;  // the base model file
  std::string file;   // the recording (frame file) appended to, then enrolled from
  std::string out;    // "": beside the base model
  std::vector<std::string> base_train;  // SVM: its training files ("": its provenance)
  double seconds_per_posture = 5.0;
  double frame_rate = 120.0;        // Hz, to turn seconds into frames (the Leap's rate)
  std::vector<std::string> labels;  // empty: the base model's classes
  std::vector<std::string> positions;
  bool operator_start = false;
  double prepare_s = 3.0;
  double max_unusable_fraction = 0.3;
  double max_speed = 0.010;
  int progress_every = 60;
  int queue_size = 1000;
  bool reject_multiple_hands = false;
  double signer_share = 0.2;
  double target_frr = -1.0;
  bool exit_when_done = true;

  EnrolNodeConfig();  // positions: the thesis' five
  // Adding a parameter: one add() line in enrol_params.cpp plus its line in config/enrol.yaml.
  core::ParamTable params();
  // The recording session for `labels` (the base model's classes when labels is empty):
  // frames_per_position = ceil(seconds_per_posture * frame_rate / positions).
  core::PostureSessionConfig session(const std::vector<std::string>& model_classes) const;
};

}  // namespace sign_hand
