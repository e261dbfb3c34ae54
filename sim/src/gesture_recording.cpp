#include "sign_hand/sim/gesture_recording.h"

#include <stdexcept>

#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/gesture_performance.h"
#include "sign_hand/sim/leap_simulator.h"
#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/posture_solver.h"
#include "sign_hand/sim/subject.h"

namespace sign_hand::sim {
namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("gesture recordings: " + what);
}

}  // namespace

std::vector<std::string> recordingGestures(const GestureRecordingConfig& c) {
  if (c.gestures.empty()) return gestureNames();
  for (const auto& g : c.gestures) gestureSpec(g);  // throws naming the known gestures
  return c.gestures;
}

std::vector<core::LabelledFrame> generateGestureRecordings(const HandModel& model,
                                                           const GestureRecordingConfig& c) {
  check(c.subjects >= 0 && c.first_subject >= 0, "subjects and first_subject must be >= 0");
  check(c.samples_per_subject >= 1, "samples_per_subject must be >= 1");
  check(c.frames_per_sample >= 1 && c.frame_step >= 1,
        "frames_per_sample and frame_step must be >= 1");
  check(c.lead_in_min_s >= 0.0 && c.lead_in_max_s >= c.lead_in_min_s,
        "need 0 <= lead_in_min_s <= lead_in_max_s");
  const auto gestures = recordingGestures(c);
  const PostureSolver solver(model);
  const int raw_frames = c.frames_per_sample * c.frame_step;

  std::vector<core::LabelledFrame> out;
  out.reserve(static_cast<std::size_t>(c.subjects) * gestures.size() * c.samples_per_subject *
              c.frames_per_sample);
  for (int s = c.first_subject; s < c.first_subject + c.subjects; ++s) {
    const SubjectParams subject = makeHumanSubject(s, c.seed, model.handLength());
    const GestureStyle style = makeGestureStyle(subject, c.seed);
    LeapSimulator leap(model, subject, c.tracking, c.seed);
    for (const std::string& name : gestures) {
      const GestureSpec& spec = gestureSpec(name);
      for (int sample = 0; sample < c.samples_per_subject; ++sample) {
        Rng rng = Rng::derive(c.seed, "gesture:" + subject.id + ":" + name,
                              static_cast<std::uint64_t>(sample));
        const GesturePerformance performance(spec, solver, subject, style, rng);
        // Gestures are made in front of the device, palm toward it, fingers up (thesis 5.3).
        const HandPlacement base = recordingPlacement("centre", subject, 0.0, rng);
        const double lead_in = rng.uniform(c.lead_in_min_s, c.lead_in_max_s);
        int dropout_at = -1, dropout_frames = 0;
        if (c.tracking.enabled && rng.chance(c.interior_dropout_probability)) {
          dropout_at = rng.uniformInt(3, c.frames_per_sample - 4) * c.frame_step;
          dropout_frames = rng.uniformInt(1, c.interior_dropout_max_frames) * c.frame_step;
        }
        leap.beginRecording(raw_frames);
        for (int k = 0; k < raw_frames; ++k) {
          if (k == dropout_at) leap.dropNext(dropout_frames);
          const double t = k / c.tracking.fps - lead_in;
          const double roll = performance.roll(t);
          const core::HandFrame frame =
              leap.step(performance.pose(t), rolledPlacement(base, roll, subject.side), roll);
          if (k % c.frame_step != 0) continue;  // the recorder keeps one frame in frame_step
          core::LabelledFrame lf;
          lf.frame = frame;
          lf.subject = subject.id;
          lf.label = name;
          lf.position = "free";
          lf.sample = sample;
          out.push_back(std::move(lf));
        }
        leap.idle(c.gap_between_recordings_s);
      }
    }
  }
  return out;
}

std::vector<std::string> describeGestureRecordings(const GestureRecordingConfig& c) {
  std::string names;
  for (const auto& g : recordingGestures(c)) names += (names.empty() ? "" : " ") + g;
  const int last = c.first_subject + c.subjects - 1;
  return {
      "sign_hand simulated dynamic gestures (sign_hand::sim, urdf/human_hand.urdf)",
      "seed " + std::to_string(c.seed) + ", subjects " + subjectId(Mode::kHri, c.first_subject) +
          ".." + subjectId(Mode::kHri, last) + ", " + std::to_string(c.samples_per_subject) +
          " sample(s) per gesture",
      "gestures: " + names,
      std::to_string(c.frames_per_sample) + " frames per sample, one every " +
          std::to_string(c.frame_step) + " device frames at " +
          std::to_string(static_cast<int>(c.tracking.fps)) +
          " fps; label = gesture, position free, sample = sample index",
      std::string("tracking faults ") + (c.tracking.enabled ? "on" : "off") +
          "; units: m, m/s, s, unit vectors; Leap device frame (datasets/README.md)",
  };
}

}  // namespace sign_hand::sim
