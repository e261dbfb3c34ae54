// Dynamic-gesture datasets recorded the thesis' way (5.2): the simulated Leap runs at 120 fps
// and the recorder keeps one frame every 0.2 s (every 24th), 30 frames a sample. Recording
// starts a little before the gesture and may stop a little early or late, so a sample has
// motionless frames at its ends (what trimming removes), and the device drops out now and then.
//
// Each (subject, gesture, sample) is one recording, deterministic in (seed, subject index,
// gesture, sample): adding subjects or samples leaves the others unchanged. Subjects are the
// posture sets' human subjects (subject.h), so disjoint index ranges never share a hand.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sign_hand/frame.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

struct GestureRecordingConfig {
  int first_subject = 0;  // subjects first_subject .. first_subject + subjects - 1
  int subjects = 10;
  int samples_per_subject = 1;        // per gesture; the frame files' "sample" index
  std::vector<std::string> gestures;  // empty: all ten
  std::uint64_t seed = 1;
  TrackingParams tracking;
  int frames_per_sample = 30;  // thesis: 30 frames ...
  int frame_step = 24;         // ... one every 24 device frames (0.2 s at 120 fps)
  // Stillness recorded before the gesture starts, s (the recording then runs a fixed 30
  // frames, so a slow gesture is cut a little short and a quick one ends in stillness).
  double lead_in_min_s = 0.0, lead_in_max_s = 0.5;
  // Extra interruptions inside a recording (beyond TrackingParams' own): probability per
  // sample and length in recorded frames (at most 5 are interpolated over, thesis 5.2).
  double interior_dropout_probability = 0.15;
  int interior_dropout_max_frames = 3;
  double gap_between_recordings_s = 2.0;
};

// Checked names of config.gestures (all ten when empty); std::invalid_argument otherwise.
std::vector<std::string> recordingGestures(const GestureRecordingConfig& config);

// Frames in recording order: subject, gesture, sample; label = gesture, position "free".
std::vector<core::LabelledFrame> generateGestureRecordings(const HandModel& model,
                                                           const GestureRecordingConfig& config);

// Provenance lines for the frame file's '#' header.
std::vector<std::string> describeGestureRecordings(const GestureRecordingConfig& config);

}  // namespace sign_hand::sim
