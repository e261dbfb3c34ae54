// A static-posture recording session as thesis 4.1 recorded them: the subject holds every
// posture at each recording position (centre, up, down, left, right) for a fixed number of
// frames, prompted for each block in turn.
//
// Frames drive the session (their stamps are its clock, so a bag or a test replays it exactly):
//   prompt -> waiting -> capturing N consecutive frames -> checked -> accepted | refused
// Waiting ends `prepare_s` after the prompt at the first usable frame, or, with
// operator_start, at the first frame after onStart(). The raw frames are kept (the training
// tool pre-processes them, as it does the simulator's); the block is checked with the
// training pipeline's own rules (data/posture_dataset.h): validateFrame, stream order and the
// static velocity gate. More than max_unusable_fraction of the block failing them refuses it,
// with the counts per reason, and the same block is asked again.
//
// Resuming: items already complete in the file (RecordedCounts) are skipped; a partly
// recorded item (the frame count was raised) records only the missing frames, as a new sample.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/record/record_event.h"
#include "sign_hand/record/recorded_counts.h"
#include "sign_hand/record/recording_session.h"

namespace sign_hand::core {

// The five positions of thesis 4.1.2, in its order.
const std::vector<std::string>& thesisPositions();

struct PostureSessionConfig {
  std::string subject;
  std::vector<std::string> labels;     // postures, in prompt order
  std::vector<std::string> positions;  // empty: thesisPositions()
  int frames_per_position = 240;
  bool operator_start = false;  // wait for onStart() instead of the prepare countdown
  double prepare_s = 3.0;       // s of frames between a prompt and an automatic start
  double max_unusable_fraction = 0.3;
  double max_speed = 0.010;  // m/s, the static gate (thesis: 10 mm/s)
  ValidationOptions validation;
  int progress_every = 60;  // frames between progress events
};

// Throws std::invalid_argument naming the field: empty subject or labels, duplicate or
// malformed names (commas, whitespace), frames_per_position < 1, fractions outside [0, 1].
void checkPostureSessionConfig(const PostureSessionConfig& config);

struct PostureItem {
  std::string label;
  std::string position;
  int frames = 0;   // to record now
  int sample = 0;   // the sample index the block is written with
  int already = 0;  // frames already in the file
};

class PostureSession : public RecordingSession {
 public:
  PostureSession(PostureSessionConfig config, const RecordedCounts& already);

  RecordEvents begin() override;  // the resume summary and the first prompt (or kFinished)
  RecordEvents onFrame(const HandFrame& frame) override;
  RecordEvents onStart() override;  // operator: start the block (operator_start), else ignored
  RecordEvents onStop() override;   // operator: abandon the block being captured, ask it again

  bool finished() const override { return next_ >= plan_.size(); }
  const std::vector<PostureItem>& plan() const { return plan_; }
  std::size_t itemsAlreadyDone() const { return done_before_; }
  std::size_t accepted() const override { return accepted_; }
  std::size_t refused() const override { return refused_; }

 private:
  enum class State { kWaiting, kCapturing, kFinished };
  std::string where() const;  // "[3/19] '5' at 'up'"
  RecordEvent prompt() const;
  void startCapture(RecordEvents& out);
  void finishCapture(RecordEvents& out);
  void advance(RecordEvents& out);

  PostureSessionConfig config_;
  std::vector<PostureItem> plan_;
  std::size_t total_items_ = 0;  // including those already done
  std::size_t done_before_ = 0;
  std::size_t next_ = 0;
  State state_ = State::kWaiting;
  bool have_prompt_stamp_ = false;
  double prompt_stamp_ = 0.0;
  bool start_requested_ = false;
  std::vector<LabelledFrame> block_;
  DefectCounter defects_;
  std::size_t moving_ = 0;
  StreamOrder order_;
  std::size_t accepted_ = 0, refused_ = 0;
};

}  // namespace sign_hand::core
