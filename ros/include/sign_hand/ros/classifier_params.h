// classifier_node's private parameters: one table (name, field, default, check, doc), read by
// the node in one loop and checked against config/classifier.yaml by a gtest. The defaults are
// the member initialisers here and in the core option structs they fill. ROS-free.
#pragma once

#include <string>

#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/pipeline/recognition_arbiter.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/util/param_table.h"

namespace sign_hand {

struct ClassifierNodeConfig {
  std::string model_path;             // "": no posture model (an error, retried)
  double model_retry_period = 5.0;    // s between attempts to load a model file
  double rejection_threshold = -1.0;  // < 0: the model's own
  core::StaticRecogniserOptions recogniser;
  // The table holds ints; the stream order keeps an int64 (deriveShared copies it).
  int stream_max_id_back = static_cast<int>(core::StreamOrderOptions().max_id_back);
  int queue_size = 500;
  double status_period = 30.0;
  double diagnostic_period = 1.0;  // s between /diagnostics updates (diagnostic_updater reads it)
  bool verbose = true;
  std::string gesture_model_path;         // "": static postures only
  double gesture_rejection_gamma = -1.0;  // < 0: the model's own
  core::GestureSpotterOptions spotter;    // moving_speed and validation follow the static path
  core::ArbiterOptions arbiter;
  std::string source_done_topic = "leap_motion/replay_done";
  // Flush on silence (gestures on): no frame for this long (s, wall clock), and what the
  // arbiter and the spotter hold goes out (pipeline/stream_silence.h). <= 0: off.
  double silence_timeout = 0.5;

  // The table over this config's fields (documented in config/classifier.yaml). Adding a
  // parameter is one add() line in classifier_params.cpp plus its line in the YAML.
  core::ParamTable params();
  // What the spotter shares with the static path: one velocity threshold routes frames both
  // ways, and both validate frames alike. Call after reading the parameters.
  void deriveShared();
};

}  // namespace sign_hand
