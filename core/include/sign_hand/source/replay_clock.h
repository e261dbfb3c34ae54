// Paces a recording (or the simulator) onto ROS time and keeps its frame ids increasing.
//
// A recorded frame k is published at  t0 + (stamp_k - stamp_0) / rate  and stamped with that
// time, as if the device had just acquired it: downstream latency figures then mean what
// they would mean live. A jump back in the source's time or ids (a loop, the next sample of a
// frame file) re-anchors the clock one frame period after the last frame, and shifts ids past
// the last one published, so consumers see one continuous stream.
#pragma once

#include <cstdint>

namespace sign_hand::core {

class ReplayClock {
 public:
  // rate: 1 = real time, 2 = twice as fast, 0 = as fast as possible (stamped "now").
  // frame_period_s: used when re-anchoring; max_gap_s: a longer gap in stamps is re-anchored.
  ReplayClock(double rate, double frame_period_s = 1.0 / 120.0, double max_gap_s = 0.5)
      : rate_(rate), period_(frame_period_s), max_gap_(max_gap_s) {}

  // The ROS time (s) at which a frame stamped source_stamp is due, given "now" for the first
  // frame and for rate 0.
  double due(double source_stamp, double now);
  // Output frame id for a source id (strictly increasing across loops and restarts).
  std::int64_t mapId(std::int64_t source_id);
  // The offset mapId() applies right now (to shift ground-truth spans consistently).
  std::int64_t idOffset() const { return id_offset_; }

 private:
  double rate_;
  double period_;
  double max_gap_;
  bool anchored_ = false;
  double wall0_ = 0.0;
  double src0_ = 0.0;
  double last_src_ = 0.0;
  double last_due_ = 0.0;
  bool have_id_ = false;
  std::int64_t id_offset_ = 0;
  std::int64_t last_out_id_ = 0;
};

}  // namespace sign_hand::core
