#include "sign_hand/sim/dropouts.h"

#include <algorithm>
#include <cmath>

namespace sign_hand::sim {

void Dropouts::beginRecording(int frames, Rng& rng) {
  frame_ = 0;
  remaining_ = 0;
  planned_.clear();
  if (!p_.enabled) return;
  const int window = std::max(1, static_cast<int>(std::lround(p_.edge_window_s * p_.fps)));
  if (rng.chance(p_.edge_dropout_probability)) {
    const int start = rng.uniformInt(0, window - 1);
    planned_.emplace_back(start, start + rng.geometric(p_.edge_dropout_mean_frames));
  }
  if (frames > 0 && rng.chance(p_.edge_dropout_probability)) {
    const int length = rng.geometric(p_.edge_dropout_mean_frames);
    const int end = frames - rng.uniformInt(0, window - 1);
    planned_.emplace_back(std::max(0, end - length), end);
  }
}

bool Dropouts::next(Rng& rng) {
  const int f = frame_++;
  // A hand out of the field of view is not a tracking fault: it is dropped with faults off too.
  if (remaining_ > 0) {
    --remaining_;
    return true;
  }
  if (!p_.enabled) return false;
  for (const auto& [first, last] : planned_)
    if (f >= first && f < last) return true;
  if (rng.chance(p_.dropout_rate_hz / p_.fps)) {
    remaining_ = rng.geometric(p_.dropout_mean_frames) - 1;
    return true;
  }
  return false;
}

}  // namespace sign_hand::sim
