// Frames lost between a source and its subscriber, from the gaps in their frame ids. A ROS
// subscription whose queue overflows drops the oldest messages without telling the callback;
// the Leap (and every source here) numbers its frames consecutively, so a gap of k ids is k
// frames that never arrived - the subscriber's drop count (issue 15, frame floods).
//
// A jump back, or forward by more than `max_gap`, is not a loss but a new stream (a restart, a
// replay that loops, a clock or id reset): counted as a restart, it starts a new reference.
#pragma once

#include <cstdint>

namespace sign_hand::core {

class FrameGapCounter {
 public:
  explicit FrameGapCounter(std::int64_t max_gap = 10'000) : max_gap_(max_gap) {}

  // Records the frame id just received.
  void observe(std::int64_t frame_id) {
    if (have_last_) {
      const std::int64_t step = frame_id - last_;
      if (step > 1 && step <= max_gap_) {
        missing_ += static_cast<std::uint64_t>(step - 1);
        ++gaps_;
      } else if (step <= 0 || step > max_gap_) {
        ++restarts_;
      }
    }
    last_ = frame_id;
    have_last_ = true;
  }

  std::uint64_t missing() const { return missing_; }  // frames never received
  std::uint64_t gaps() const { return gaps_; }        // runs of missing frames
  std::uint64_t restarts() const { return restarts_; }

 private:
  std::int64_t max_gap_;
  std::int64_t last_ = 0;
  bool have_last_ = false;
  std::uint64_t missing_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t restarts_ = 0;
};

}  // namespace sign_hand::core
