#include "sign_hand/source/replay_clock.h"

namespace sign_hand::core {

double ReplayClock::due(double source_stamp, double now) {
  if (rate_ <= 0.0) return now;
  if (!anchored_) {
    anchored_ = true;
    wall0_ = now;
    src0_ = source_stamp;
  } else {
    const double step = source_stamp - last_src_;
    if (step < 0.0 || step > max_gap_) {
      // Continue one frame period after the last due time, as if the recording were seamless.
      wall0_ = last_due_ + period_ / rate_;
      src0_ = source_stamp;
    }
  }
  last_src_ = source_stamp;
  last_due_ = wall0_ + (source_stamp - src0_) / rate_;
  return last_due_;
}

std::int64_t ReplayClock::mapId(std::int64_t source_id) {
  if (have_id_ && source_id + id_offset_ <= last_out_id_) id_offset_ = last_out_id_ + 1 - source_id;
  have_id_ = true;
  last_out_id_ = source_id + id_offset_;
  return last_out_id_;
}

}  // namespace sign_hand::core
