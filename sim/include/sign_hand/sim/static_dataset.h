// Static-posture datasets as thesis 4.1 recorded them: every subject holds every posture in
// each recording position for a fixed number of frames. Each (subject, label, position,
// sample) is one recording: its own small variation of the posture and placement, its own edge
// dropouts. Deterministic in (seed, subject index, label, position, sample).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sign_hand/frame.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/robot_performer.h"
#include "sign_hand/sim/subject.h"
#include "sign_hand/sim/tracking_params.h"

namespace sign_hand::sim {

// Short recordings of averaged frames, as the real static set has them (issue 10:
// "short recordings of about 11 averaged frames each"): every recording gets its own length,
// in averaged frames, and each written frame is the average of raw_frames_per_average device
// frames (the valid ones among them; none valid: an invalid frame). Off: every recording has
// frames_per_position raw frames. The spread, limits and raw frames per average are
// assumptions (docs/simulator.md).
struct ShortRecordings {
  bool enabled = false;
  double mean_frames = 11.0;  // issue 10
  double sd_frames = 3.0;
  int min_frames = 3;
  int max_frames = 20;
  int raw_frames_per_average = 10;  // 1/12 s at 120 fps
};

struct StaticDatasetConfig {
  Mode mode = Mode::kHri;
  int first_subject = 0;  // subjects first_subject .. first_subject + subjects - 1
  int subjects = 10;
  int frames_per_position = 240;       // per recording (2 s at 120 fps)
  int recordings_per_position = 1;     // the frame files' "sample" index runs over these
  std::vector<std::string> labels;     // empty: all of the mode's postures
  std::vector<std::string> positions;  // empty: HRI the five of thesis 4.1.2, RRI centre only
  std::uint64_t seed = 1;
  TrackingParams tracking;
  SubjectVariation variation;  // HRI's population of signers (posture_styles: per-posture habits)
  ShortRecordings short_recordings;
  double gap_between_recordings_s = 2.0;  // stamps and frame ids jump by this between recordings
  // RRI: robot A (robot_performer.h), rendered from its own URDF at the pose table's commands;
  // null loads RobotPerformer::loadDefault(). HRI ignores it.
  std::shared_ptr<const RobotPerformer> robot;
};

// The labels and positions a config stands for (defaults filled in, names checked); throws
// std::invalid_argument naming the field and the accepted values.
std::vector<std::string> datasetLabels(const StaticDatasetConfig& config);
std::vector<std::string> datasetPositions(const StaticDatasetConfig& config);

// `model`: the human hand (HRI); RRI renders config.robot's hand instead.
std::vector<core::LabelledFrame> generateStaticDataset(const HandModel& model,
                                                       const StaticDatasetConfig& config);

// The recording's length in written frames: frames_per_position, or with short recordings
// its own draw (deterministic in seed, subject id, label, position and sample).
int recordingFrames(const StaticDatasetConfig& config, const std::string& subject_id,
                    const std::string& label, const std::string& position, int sample);

// The real-recording effects by name (issue 10 item 6; docs/simulator.md): "hand_type_flips",
// "short_recordings", "occlusion_guesses", "posture_styles", "orientation_habits" (each
// signer's own turn of the hand, some palms turned away; HRI only: the robot has none), or
// "all" for the five. Switches each named effect on in `config`, with its default
// magnitudes; throws std::invalid_argument naming the accepted names.
void enableRealEffects(StaticDatasetConfig& config, const std::vector<std::string>& names);
// For sensitivity runs: multiplies the strength of the effects by `factor` (>= 0): the flip
// rate, the occlusion-guess rate and error, the posture habits' spreads, the orientation
// habits' spreads and palm-away probabilities (capped at 1; the palm-away roll and the short
// recordings' lengths are kinds, not strengths: unchanged). Throws std::invalid_argument for a
// negative or non-finite factor.
void scaleRealEffects(StaticDatasetConfig& config, double factor);
// The effects that are on, comma-separated in the order above ("" for none).
std::string realEffectsName(const StaticDatasetConfig& config);
const std::vector<std::string>& realEffectNames();

// Provenance lines for the frame file's '#' header: generator, seed, subjects, units.
std::vector<std::string> describeDataset(const StaticDatasetConfig& config);

}  // namespace sign_hand::sim
