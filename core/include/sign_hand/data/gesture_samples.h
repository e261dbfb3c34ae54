// From gesture frame files to classifier data: the rows of one recording (same subject,
// label and sample index, consecutive in the file) become one sample, which goes through
// rawGestureFromFrames and preprocessGesture (thesis 5.2); dropped samples are counted per
// reason and described, so that they can be re-recorded.
//
// Lives with the gesture simulator because it reads exactly what `simulate gestures` writes
// (datasets/README.md); recordings made with the real device use the same layout.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "sign_hand/dynamic/gesture_dataset.h"
#include "sign_hand/dynamic/gesture_preprocess.h"
#include "sign_hand/frame.h"

namespace sign_hand::core {

struct GestureRecording {
  std::string subject;
  std::string label;
  int sample = 0;
  std::vector<HandFrame> frames;  // in file order
};

// Consecutive rows with equal (subject, label, sample) form one recording; rows with an empty
// label (session transitions) are skipped.
std::vector<GestureRecording> groupGestureRecordings(const std::vector<LabelledFrame>& rows);

struct PreparedGestures {
  GestureDataset data;                         // the samples that passed pre-processing
  std::vector<std::string> subjects;           // per sample in `data`
  std::size_t recordings = 0;                  // seen
  std::map<std::string, std::size_t> dropped;  // per gestureDropName, plus "unknown_class"
  std::vector<std::string> messages;           // first max_messages: "s03 grab #0: reason"
  std::size_t droppedTotal() const;
};

// class_names: the classes, in order; empty: every label, in order of first appearance.
// Recordings of other labels are dropped as "unknown_class".
PreparedGestures prepareGestures(const std::vector<GestureRecording>& recordings,
                                 const std::vector<std::string>& class_names,
                                 const GesturePreprocessOptions& options = {},
                                 std::size_t max_messages = 10);

}  // namespace sign_hand::core
