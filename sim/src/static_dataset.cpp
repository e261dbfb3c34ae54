#include "sign_hand/sim/static_dataset.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sign_hand/preprocess/frame_average.h"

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

int recordingFrames(const StaticDatasetConfig& c, const std::string& subject_id,
                    const std::string& label, const std::string& position, int sample) {
  const ShortRecordings& r = c.short_recordings;
  if (!r.enabled) return c.frames_per_position;
  // A stream of its own, so the lengths do not move the postures or the tracking faults.
  Rng rng = Rng::derive(c.seed, "recording_length:" + subject_id + ":" + label + ":" + position,
                        static_cast<std::uint64_t>(sample));
  const double n = std::round(rng.normal(r.mean_frames, r.sd_frames));
  return static_cast<int>(
      std::clamp(n, static_cast<double>(r.min_frames), static_cast<double>(r.max_frames)));
}

std::vector<core::LabelledFrame> generateStaticDataset(const HandModel& model,
                                                       const StaticDatasetConfig& c) {
  if (c.subjects < 0)
    throw std::invalid_argument("subjects must be >= 0, got " + std::to_string(c.subjects));
  if (c.first_subject < 0) throw std::invalid_argument("first_subject must be >= 0");
  if (c.frames_per_position < 1) throw std::invalid_argument("frames_per_position must be >= 1");
  if (c.recordings_per_position < 1)
    throw std::invalid_argument("recordings_per_position must be >= 1");
  const ShortRecordings& shorts = c.short_recordings;
  if (shorts.enabled && (shorts.min_frames < 1 || shorts.max_frames < shorts.min_frames ||
                         shorts.raw_frames_per_average < 1 || !(shorts.sd_frames >= 0.0)))
    throw std::invalid_argument(
        "short recordings need 1 <= min_frames <= max_frames, raw_frames_per_average >= 1 and "
        "sd_frames >= 0");
  const auto labels = datasetLabels(c);
  const auto positions = datasetPositions(c);
  std::shared_ptr<const RobotPerformer> robot;
  if (c.mode == Mode::kRri) robot = c.robot ? c.robot : RobotPerformer::loadDefault();
  for (const auto& l : labels)
    if (robot) robot->command(l);  // throws naming the pose file
  const HandModel& hand = robot ? robot->model() : model;
  const PostureSolver solver(hand);
  const double reference_length = hand.handLength();

  std::vector<core::HandFrame> raw;  // one averaging window (short recordings)
  std::vector<core::LabelledFrame> out;
  out.reserve(static_cast<std::size_t>(c.subjects) * labels.size() * positions.size() *
              c.recordings_per_position * c.frames_per_position);
  for (int s = c.first_subject; s < c.first_subject + c.subjects; ++s) {
    const SubjectParams subject = makeSubject(c.mode, s, c.seed, reference_length, c.variation);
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
          HandPlacement placement = recordingPlacement(positions[pi], subject, roll, rng);
          if (subject.placement.hasOrientationHabit()) {
            // A stream of its own per recording, so the habit moves nothing else.
            Rng orient = Rng::derive(
                c.seed, "orientation:" + subject.id + ":" + labels[li] + ":" + positions[pi],
                static_cast<std::uint64_t>(sample));
            double added = 0.0;
            placement = withOrientationHabit(placement, subject, orient, &added);
            roll += added;  // the device's occlusion faults see the whole roll
          }
          const int written = recordingFrames(c, subject.id, labels[li], positions[pi], sample);
          const int per_frame = shorts.enabled ? shorts.raw_frames_per_average : 1;
          leap.beginRecording(written * per_frame);
          for (int k = 0; k < written; ++k) {
            core::LabelledFrame lf;
            if (per_frame == 1) {
              lf.frame = leap.step(pose, placement, roll);
            } else {
              raw.clear();
              core::HandFrame last;
              for (int r = 0; r < per_frame; ++r) {
                last = leap.step(pose, placement, roll);
                if (last.valid) raw.push_back(last);
              }
              // The recorder averages what the device reported valid; a window with none is
              // written as the invalid frame the device gave.
              lf.frame = raw.empty() ? last : core::averageFrames(raw.begin(), raw.end());
            }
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

const std::vector<std::string>& realEffectNames() {
  static const std::vector<std::string> names = {"hand_type_flips", "short_recordings",
                                                 "occlusion_guesses", "posture_styles",
                                                 "orientation_habits"};
  return names;
}

void enableRealEffects(StaticDatasetConfig& c, const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    const bool all = n == "all";
    bool known = all;
    if (all || n == "hand_type_flips") c.tracking.hand_type_flips = known = true;
    if (all || n == "short_recordings") c.short_recordings.enabled = known = true;
    if (all || n == "occlusion_guesses") c.tracking.occlusion_guesses = known = true;
    if (all || n == "posture_styles") c.variation.posture_styles = known = true;
    if (all || n == "orientation_habits") c.variation.orientation_habits = known = true;
    if (!known) {
      std::string list;
      for (const auto& e : realEffectNames()) list += e + ", ";
      throw std::invalid_argument("unknown real-recording effect '" + n + "' (expected " + list +
                                  "or all)");
    }
  }
}

void scaleRealEffects(StaticDatasetConfig& c, double k) {
  if (!(k >= 0.0) || !std::isfinite(k))
    throw std::invalid_argument("effects scale must be finite and >= 0, got " + std::to_string(k));
  c.tracking.flip_rate_hz *= k;
  c.tracking.occlusion_guess_rate_hz *= k;
  c.tracking.occlusion_guess_error_sd_rad *= k;
  SubjectVariation& v = c.variation;
  v.posture_closure_sd *= k;
  v.posture_flex_sd_rad *= k;
  v.posture_spread_sd_rad *= k;
  v.posture_thumb_sd_rad *= k;
  v.posture_thumb_reach_sd_m *= k;
  v.orientation_offset_sd_rad *= k;
  v.orientation_jitter_sd_rad *= k;
  v.palm_away_signer_probability = std::min(1.0, v.palm_away_signer_probability * k);
  v.palm_away_others_probability = std::min(1.0, v.palm_away_others_probability * k);
}

std::string realEffectsName(const StaticDatasetConfig& c) {
  const bool on[] = {c.tracking.hand_type_flips, c.short_recordings.enabled,
                     c.tracking.occlusion_guesses, c.variation.posture_styles,
                     c.variation.orientation_habits};
  std::string out;
  for (std::size_t i = 0; i < realEffectNames().size(); ++i)
    if (on[i]) out += (out.empty() ? "" : ",") + realEffectNames()[i];
  return out;
}

std::vector<std::string> describeDataset(const StaticDatasetConfig& c) {
  std::string labels, positions;
  for (const auto& l : datasetLabels(c)) labels += (labels.empty() ? "" : " ") + l;
  for (const auto& p : datasetPositions(c)) positions += (positions.empty() ? "" : " ") + p;
  const int last = c.first_subject + c.subjects - 1;
  std::vector<std::string> lines = {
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
  // Only when some real-recording effect is on: the plain files' headers stay as they were.
  const std::string effects = realEffectsName(c);
  if (!effects.empty()) {
    std::string line = "real-recording effects (docs/simulator.md): " + effects;
    if (c.short_recordings.enabled)
      line += "; short recordings of about " +
              std::to_string(static_cast<int>(c.short_recordings.mean_frames)) +
              " written frames (" + std::to_string(c.short_recordings.min_frames) + ".." +
              std::to_string(c.short_recordings.max_frames) + "), each the average of " +
              std::to_string(c.short_recordings.raw_frames_per_average) +
              " device frames; frames_per_position not used";
    if (c.tracking.flip_rate_hz != TrackingParams{}.flip_rate_hz ||
        c.variation.posture_flex_sd_rad != SubjectVariation{}.posture_flex_sd_rad)
      line += "; strengths scaled (flip rate " + std::to_string(c.tracking.flip_rate_hz) +
              " /s, habit flexion sd " + std::to_string(c.variation.posture_flex_sd_rad) + " rad)";
    lines.push_back(line);
  }
  return lines;
}

}  // namespace sign_hand::sim
