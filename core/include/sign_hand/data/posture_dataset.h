// The static training pipeline of thesis 4.2-4.3: labelled frames from frame files in,
// one feature vector per refined (averaged) frame out.
//
// Frames are grouped by (subject, label, position, sample), groups in order of first
// appearance and frames in file order. Within a group, each frame
//   1. must pass validateFrame (else dropped, counted per defect),
//   2. must continue the stream in time (StreamOrder; else dropped as time_backwards),
//   3. must be still: palm and fingertips under the velocity gate (thesis: 10 mm/s),
//   4. must have the recording's hand type: a frame whose left/right differs from the side
//      most of the group's valid frames have is a hand-type flip of the device (issue 10:
//      seen in real recordings; the SDK fitted the other hand's model, so its palm normal and
//      anything read in the hand's own frame are turned over) and is dropped, counted,
// and the surviving frames are averaged in non-overlapping blocks; each block's average yields
// one feature vector.
//
// Blocks are in seconds (issue 10: a device's frame rate varies, and short real recordings
// never fill a block counted in frames): a block takes the still frames whose stamps lie
// within block_seconds of its first frame. block_seconds = 0 counts block_size frames
// instead. A group's last, partial block is kept when it covers at least min_partial_block
// of a block (its frames' span plus one mean frame interval, or its frame count), else
// dropped and counted. A last block of one frame has no span of its own: it is given the
// group's mean frame interval (a short recording of averaged frames, issue 10, whose frames
// are further apart than a block is long, keeps its last frame like the others).
//
// Block length: the thesis averaged every 100 frames (2,000 frames -> 20 refined frames per
// position). Our recordings hold about 240 frames per position at the Leap's 120 fps, so the
// default is 0.08 s (10 frames at 120 fps): it keeps the thesis' jitter suppression at the
// scale the averaging needs while leaving ~24 training vectors per position instead of 2.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/frame.h"
#include "sign_hand/preprocess/frame_validation.h"

namespace sign_hand::core {

struct PostureDatasetOptions {
  // makePostureFeature name. The one default of every tool (train, evaluate, export_grt,
  // bench_*, enrol's base training) and so of the shipped models: not the thesis' 9-D
  // distances (--feature thesis_distances_9d) but the feature with the best leave-subjects-out
  // accuracy on the real-like simulated signers, rejection counted as wrong, that also sees
  // orientation and works off the device's axis (oriented_pose_feature.h; docs/simulator.md,
  // "Choosing the posture feature"; issue 10 item 3).
  std::string feature = "sightline_pose_35d";
  double block_seconds = 0.08;     // s of still frames averaged into one vector; 0: block_size
  std::size_t block_size = 10;     // frames per block when block_seconds = 0 (thesis: 100)
  double min_partial_block = 0.5;  // a last partial block filling this fraction is kept
  double max_speed = 0.010;        // m/s, the static gate (thesis: 10 mm/s)
  ValidationOptions validation;    // what validateFrame refuses
};

// A feature matrix with labels. Rows are row-major in `features` (size() * dimension).
struct PostureDataset {
  std::string feature_name;
  std::string feature_units;
  int dimension = 0;
  std::vector<std::string> class_names;  // label index -> name
  std::vector<double> features;
  std::vector<int> labels;            // per row, index into class_names
  std::vector<std::string> subjects;  // per row, who signed it

  std::size_t size() const { return labels.size(); }
  const double* row(std::size_t i) const {
    return features.data() + i * static_cast<std::size_t>(dimension);
  }
  // Appends one row (dimension values).
  void add(const double* feature, int label, const std::string& subject);
  // Rows per class, indexed like class_names.
  std::vector<std::size_t> classCounts() const;
};

// What the pipeline did with the frames it was given.
struct PostureDatasetReport {
  std::size_t frames_in = 0;
  DefectCounter defects;                    // invalid and out-of-order frames, per reason
  std::size_t frames_unknown_label = 0;     // label not among the requested classes
  std::size_t frames_moving = 0;            // failed the velocity gate
  std::size_t frames_side_flipped = 0;      // the other hand type than the group's (a flip)
  std::size_t frames_averaged = 0;          // went into a refined frame
  std::size_t frames_incomplete_block = 0;  // a group's unfinished last block, dropped
  std::size_t partial_blocks_kept = 0;      // last blocks kept though partial
  std::size_t groups = 0;
  std::size_t rows = 0;  // refined frames = feature vectors produced

  std::string summary() const;  // one line, for tools' logs
};

// Orders class names "naturally": names that are integers first, numerically (0, 1, ..., 9,
// 10), then the rest in byte order (A, B, C, ...). Duplicates are removed.
std::vector<std::string> naturalClassOrder(std::vector<std::string> names);

// The pipeline up to the refined frames (before the feature): what the benchmark and any
// feature experiments start from. Rows are in the order buildPostureDataset produces.
struct RefinedPostureFrames {
  std::vector<std::string> class_names;
  std::vector<HandFrame> frames;      // one averaged frame per block
  std::vector<int> labels;            // per frame, index into class_names
  std::vector<std::string> subjects;  // per frame
};
RefinedPostureFrames refinePostureFrames(const std::vector<LabelledFrame>& frames,
                                         const std::vector<std::string>& class_names = {},
                                         const PostureDatasetOptions& options = {},
                                         PostureDatasetReport* report = nullptr);

// Runs the pipeline. `class_names` fixes the classes and their order (frames of other labels
// are dropped and counted); empty means every label present, in naturalClassOrder.
// Unlabelled frames (label "") are always dropped as unknown. Throws std::invalid_argument
// for an unknown feature name or a class name containing whitespace.
PostureDataset buildPostureDataset(const std::vector<LabelledFrame>& frames,
                                   const std::vector<std::string>& class_names = {},
                                   const PostureDatasetOptions& options = {},
                                   PostureDatasetReport* report = nullptr);

}  // namespace sign_hand::core
