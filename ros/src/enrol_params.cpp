#include "sign_hand/ros/enrol_params.h"

#include <cmath>

namespace sign_hand {

EnrolNodeConfig::EnrolNodeConfig() { positions = core::thesisPositions(); }

core::ParamTable EnrolNodeConfig::params() {
  using namespace core;
  ParamTable t;
  t.add("name", &name, "required: the signer (letters, digits, _ -); names the adapted model",
        notEmpty())
      .add("model", &model, "required: the base model file", notEmpty())
      .add("file", &file, "required: the recording to append to and enrol from", notEmpty())
      .add("out", &out, "the adapted model; empty: <model>.<name>.model beside the base")
      .add("base_train", &base_train, "SVM: its training frame files; empty: its provenance")
      .add("seconds_per_posture", &seconds_per_posture, "s of each posture, over all positions",
           inRange(0.05, 600.0))
      .add("frame_rate", &frame_rate, "Hz, turns seconds into frames", inRange(1.0, 1000.0))
      .add("labels", &labels, "postures to prompt; empty: the base model's classes")
      .add("positions", &positions, "recording positions, each prompted in turn")
      .add("operator_start", &operator_start, "each block starts on ~start")
      .add("prepare_time", &prepare_s, "s between a prompt and the automatic start")
      .add("max_unusable_fraction", &max_unusable_fraction, "refuse a block above this")
      .add("static_max_speed", &max_speed, "m/s, the static gate")
      .add("progress_every", &progress_every, "frames between progress lines")
      .add("queue_size", &queue_size, "frames buffered on the subscription", atLeast(1))
      .add("reject_multiple_hands", &reject_multiple_hands, "two hands in view: unusable")
      .add("signer_share", &signer_share, "the signer's copies / base rows (enrolment.h)",
           inRange(1e-4, 100.0))
      .add("target_frr", &target_frr, "false-reject rate aimed at; < 0: the base model's")
      .add("exit_when_done", &exit_when_done, "end the node once the model is written");
  return t;
}

core::PostureSessionConfig EnrolNodeConfig::session(
    const std::vector<std::string>& model_classes) const {
  core::PostureSessionConfig c;
  c.subject = name;
  c.labels = labels.empty() ? model_classes : labels;
  c.positions = positions;
  const std::size_t n = positions.empty() ? core::thesisPositions().size() : positions.size();
  c.frames_per_position =
      static_cast<int>(std::ceil(seconds_per_posture * frame_rate / static_cast<double>(n)));
  c.operator_start = operator_start;
  c.prepare_s = prepare_s;
  c.max_unusable_fraction = max_unusable_fraction;
  c.max_speed = max_speed;
  c.validation.reject_multiple_hands = reject_multiple_hands;
  c.progress_every = progress_every;
  return c;
}

}  // namespace sign_hand
