// A dynamic-gesture recording session as thesis 5.1-5.2 recorded them: per gesture a number
// of samples, each 30 frames taken one every 0.2 s, started by the operator (onStart) and
// ended after the 30th frame; onStop() during a capture abandons it. A finished capture is
// pre-processed with the training tools' rules (dynamic/gesture_preprocess.h: invalid ends,
// interior runs of at most 5 invalid frames, at most 30 % motionless frames trimmed, hand up),
// after a first check that at most max_invalid_fraction of its frames are invalid. A sample
// that fails is refused with the reason and asked again; an accepted one is kept raw (the
// tools pre-process it again when they read it), labelled position "free" as the simulator's
// gesture files are.
//
// Frame stamps are the clock: the first frame after onStart() is taken, then the first frame
// at or after each further 0.2 s step (device frames arrive every ~8 ms).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/dynamic/gesture_preprocess.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/record/record_event.h"
#include "sign_hand/record/recorded_counts.h"
#include "sign_hand/record/recording_session.h"

namespace sign_hand::core {

constexpr const char* kGesturePosition = "free";

struct GestureCaptureConfig {
  std::string subject;
  std::vector<std::string> gestures;  // in prompt order
  int samples_per_gesture = 10;       // thesis: ten per class
  int frames_per_sample = 30;         // thesis: 30 frames ...
  double frame_interval_s = 0.2;      // ... one every 0.2 s
  double max_invalid_fraction = 0.2;  // of a capture's frames, before pre-processing
  GesturePreprocessOptions preprocess;
  ValidationOptions validation;
  int progress_every = 5;  // captured frames between progress events
};

// Throws std::invalid_argument naming the field.
void checkGestureCaptureConfig(const GestureCaptureConfig& config);

struct GestureItem {
  std::string label;
  int sample = 0;  // the sample index the capture is written with
  int number = 0;  // 1-based, of samples_per_gesture
};

class GestureCapture : public RecordingSession {
 public:
  GestureCapture(GestureCaptureConfig config, const RecordedCounts& already);

  RecordEvents begin() override;
  RecordEvents onFrame(const HandFrame& frame) override;
  RecordEvents onStart() override;
  RecordEvents onStop() override;

  bool finished() const override { return next_ >= plan_.size(); }
  const std::vector<GestureItem>& plan() const { return plan_; }
  std::size_t itemsAlreadyDone() const { return done_before_; }
  std::size_t accepted() const override { return accepted_; }
  std::size_t refused() const override { return refused_; }
  bool capturing() const { return capturing_; }

 private:
  std::string where() const;  // "[3/100] 'grab' sample 3/10"
  RecordEvent prompt() const;
  void finishCapture(RecordEvents& out);
  void advance(RecordEvents& out);

  GestureCaptureConfig config_;
  std::vector<GestureItem> plan_;
  std::size_t total_items_ = 0;
  std::size_t done_before_ = 0;
  std::size_t next_ = 0;
  bool capturing_ = false;
  bool start_requested_ = false;
  double next_due_ = 0.0;
  std::vector<LabelledFrame> frames_;
  std::size_t accepted_ = 0, refused_ = 0;
};

}  // namespace sign_hand::core
