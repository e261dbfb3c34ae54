#include "sign_hand/ros/recorder_params.h"

namespace sign_hand {

RecorderNodeConfig::RecorderNodeConfig() {
  posture.labels = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
  posture.positions = core::thesisPositions();
  gesture.gestures = {"grab", "click", "one", "four", "come", "no", "good", "ok", "L", "love"};
}

core::ParamTable RecorderNodeConfig::params() {
  using namespace core;
  PostureSessionConfig& p = posture;
  GestureCaptureConfig& g = gesture;
  ParamTable t;
  t.add("mode", &mode, "static (postures) or dynamic (gestures)", oneOf({"static", "dynamic"}))
      .add("subject", &subject, "who signs: required, no commas or spaces")
      .add("file", &file, "required: the frame file to append to", notEmpty())
      .add("exit_when_done", &exit_when_done, "end the node once everything is recorded")
      .add("queue_size", &queue_size, "frames buffered on the subscription", atLeast(1))
      .add("reject_multiple_hands", &reject_multiple_hands, "two hands in view: unusable")
      // static postures (thesis 4.1)
      .add("labels", &p.labels, "postures to prompt, in order")
      .add("positions", &p.positions, "recording positions, each prompted in turn")
      .add("frames_per_position", &p.frames_per_position, "raw frames per posture and position")
      .add("operator_start", &p.operator_start, "each block starts on ~start")
      .add("prepare_time", &p.prepare_s, "s between a prompt and the automatic start")
      .add("max_unusable_fraction", &p.max_unusable_fraction, "refuse a block above this")
      .add("static_max_speed", &p.max_speed, "m/s, the static gate")
      .add("progress_every", &p.progress_every, "frames between progress lines")
      // dynamic gestures (thesis 5.1-5.2)
      .add("gestures", &g.gestures, "gestures to prompt, in order")
      .add("samples_per_gesture", &g.samples_per_gesture, "samples per class")
      .add("frames_per_sample", &g.frames_per_sample, "frames per sample")
      .add("frame_interval", &g.frame_interval_s, "s between a sample's frames")
      .add("max_invalid_fraction", &g.max_invalid_fraction, "refuse a sample above this")
      .add("max_interior_invalid_run", &g.preprocess.max_interior_invalid_run,
           "longest run of invalid frames kept")
      .add("max_trim_fraction", &g.preprocess.trim.max_trim_fraction,
           "more trimmed as motionless drops the sample")
      .add("trim_motion_threshold", &g.preprocess.trim.motion_threshold,
           "motion below this fraction of the largest is still")
      .add("min_length", &g.preprocess.min_length, "frames left after trimming")
      .add("check_hand_up", &g.preprocess.check_hand_up, "the hand must point up")
      .add("gesture_progress_every", &g.progress_every, "captured frames between progress lines");
  return t;
}

void RecorderNodeConfig::deriveShared() {
  posture.subject = gesture.subject = subject;
  posture.validation.reject_multiple_hands = reject_multiple_hands;
  gesture.validation.reject_multiple_hands = reject_multiple_hands;
}

}  // namespace sign_hand
