// What a recording session tells its operator and its writer: prompts, progress, refusals
// and accepted samples. The sessions (posture_session.h, gesture_capture.h) return events;
// the recorder node prints them and appends accepted samples to the frame file, so the
// sessions stay free of ROS and of file I/O and can be tested frame by frame.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/frame.h"

namespace sign_hand::core {

enum class RecordEventKind {
  kInfo,       // resume summary, ignored commands
  kPrompt,     // what to sign next
  kStarted,    // capture began
  kProgress,   // frames captured so far
  kRefused,    // the capture failed pre-processing; the same item is asked again
  kCancelled,  // the operator stopped the capture; the same item is asked again
  kAccepted,   // `sample` holds the frames to append, labelled
  kFinished,   // every item is recorded
};
const char* recordEventKindName(RecordEventKind kind);  // "prompt", "refused", ...

struct RecordEvent {
  RecordEventKind kind = RecordEventKind::kInfo;
  std::string text;                   // one line for the operator
  std::vector<LabelledFrame> sample;  // kAccepted only
  std::string note;                   // kAccepted only: the block's provenance (frame_file.h)
};

using RecordEvents = std::vector<RecordEvent>;

}  // namespace sign_hand::core
