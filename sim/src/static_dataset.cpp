#include "sign_hand/sim/static_dataset.h"

#include <stdexcept>

#include "sign_hand/sim/leap_simulator.h"
#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/posture_library.h"
#include "sign_hand/sim/posture_solver.h"

namespace sign_hand::sim {

std::vector<std::string> datasetLabels(const StaticDatasetConfig& c) {
  if (c.labels.empty()) return postureLabels(c.mode);
  for (const auto& l : c.labels) postureSpec(c.mode, l);  // throws naming the known labels
  return c.labels;
}

std::vector<std::string> datasetPositions(const StaticDatasetConfig& c) {
  if (c.positions.empty())
    return c.mode == Mode::kRri ? std::vector<std::string>{"centre"} : positionNames();
  for (const auto& p : c.positions)
    if (!isPosition(p)) nominalPlacement(p, 0.35, 0.0);  // throws naming the known positions
  return c.positions;
}

std::vector<core::LabelledFrame> generateStaticDataset(const HandModel& model,
                                                       const StaticDatasetConfig& c) {
  if (c.subjects < 0)
    throw std::invalid_argument("subjects must be >= 0, got " + std::to_string(c.subjects));
  if (c.first_subject < 0) throw std::invalid_argument("first_subject must be >= 0");
  if (c.frames_per_position < 1) throw std::invalid_argument("frames_per_position must be >= 1");
  if (c.recordings_per_position < 1)
    throw std::invalid_argument("recordings_per_position must be >= 1");
  const auto labels = datasetLabels(c);
  const auto positions = datasetPositions(c);
  std::shared_ptr<const RobotPerformer> robot;
  if (c.mode == Mode::kRri) robot = c.robot ? c.robot : RobotPerformer::loadDefault();
  for (const auto& l : labels)
    if (robot) robot->command(l);  // throws naming the pose file
  const HandModel& hand = robot ? robot->model() : model;
  const PostureSolver solver(hand);
  const double reference_length = hand.handLength();

  std::vector<core::LabelledFrame> out;
  out.reserve(static_cast<std::size_t>(c.subjects) * labels.size() * positions.size() *
              c.recordings_per_position * c.frames_per_position);
  for (int s = c.first_subject; s < c.first_subject + c.subjects; ++s) {
    const SubjectParams subject = makeSubject(c.mode, s, c.seed, reference_length);
    LeapSimulator leap(hand, subject, c.tracking, c.seed);
    for (std::size_t li = 0; li < labels.size(); ++li) {
      const PostureSpec& spec = postureSpec(c.mode, labels[li]);
      for (std::size_t pi = 0; pi < positions.size(); ++pi) {
        for (int sample = 0; sample < c.recordings_per_position; ++sample) {
          // One stream per recording: changing the frame count or adding a label leaves the
          // other recordings' postures where they were.
          Rng rng = Rng::derive(c.seed,
                                "recording:" + subject.id + ":" + labels[li] + ":" + positions[pi],
                                static_cast<std::uint64_t>(sample));
          HandPose pose;
          double roll = 0.0;
          if (robot) {  // robot A moves to the pose table's command for the label
            const RobotCommand& command = robot->command(labels[li]);
            pose = robot->pose(command, subject, &rng);
            roll = robot->wristRoll(command, subject, &rng);
          } else {
            pose = solver.solve(spec, subject, &rng);
            roll = solver.wristRoll(spec, subject, &rng);
          }
          const HandPlacement placement = recordingPlacement(positions[pi], subject, roll, rng);
          leap.beginRecording(c.frames_per_position);
          for (int k = 0; k < c.frames_per_position; ++k) {
            core::LabelledFrame lf;
            lf.frame = leap.step(pose, placement, roll);
            lf.subject = subject.id;
            lf.label = labels[li];
            lf.position = positions[pi];
            lf.sample = sample;
            out.push_back(std::move(lf));
          }
          leap.idle(c.gap_between_recordings_s);
        }
      }
    }
  }
  return out;
}

std::vector<std::string> describeDataset(const StaticDatasetConfig& c) {
  std::string labels, positions;
  for (const auto& l : datasetLabels(c)) labels += (labels.empty() ? "" : " ") + l;
  for (const auto& p : datasetPositions(c)) positions += (positions.empty() ? "" : " ") + p;
  const int last = c.first_subject + c.subjects - 1;
  return {
      c.mode == Mode::kRri
          ? "sign_hand simulated static postures (sign_hand::sim, robot A: urdf/robot_hand.urdf "
            "at config/poses.yaml's commands)"
          : "sign_hand simulated static postures (sign_hand::sim, urdf/human_hand.urdf)",
      "mode " + std::string(modeName(c.mode)) + ", seed " + std::to_string(c.seed) + ", subjects " +
          subjectId(c.mode, c.first_subject) + ".." + subjectId(c.mode, last),
      "labels: " + labels,
      "positions: " + positions + "; " + std::to_string(c.frames_per_position) + " frames x " +
          std::to_string(c.recordings_per_position) + " recording(s) each at " +
          std::to_string(static_cast<int>(c.tracking.fps)) + " fps",
      std::string("tracking faults ") + (c.tracking.enabled ? "on" : "off") +
          "; units: m, m/s, s, unit vectors; Leap device frame (datasets/README.md)",
  };
}

}  // namespace sign_hand::sim
