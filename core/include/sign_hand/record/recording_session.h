// The operator-facing interface both recording sessions share (posture_session.h for static
// postures, gesture_capture.h for dynamic gestures), so the recorder node drives either.
#pragma once

#include "sign_hand/frame.h"
#include "sign_hand/record/record_event.h"

namespace sign_hand::core {

class RecordingSession {
 public:
  virtual ~RecordingSession() = default;
  virtual RecordEvents begin() = 0;  // resume summary and the first prompt (or kFinished)
  virtual RecordEvents onFrame(const HandFrame& frame) = 0;
  virtual RecordEvents onStart() = 0;  // the operator's start
  virtual RecordEvents onStop() = 0;   // the operator's stop: abandon the capture in progress
  virtual bool finished() const = 0;
  virtual std::size_t accepted() const = 0;  // this session
  virtual std::size_t refused() const = 0;
};

}  // namespace sign_hand::core
