#include "sign_hand/actuate/trajectory.h"

#include <algorithm>
#include <cstddef>

namespace sign_hand::actuate {

double minimumJerk(double s) {
  s = std::min(1.0, std::max(0.0, s));
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

std::vector<double> Trajectory::sample(double t) const {
  if (keyframes.empty()) return {};
  if (!(t > keyframes.front().time)) return keyframes.front().targets;  // also NaN
  if (t >= keyframes.back().time) return keyframes.back().targets;
  // First keyframe after t; the segment is [k-1, k).
  const auto next = std::upper_bound(keyframes.begin(), keyframes.end(), t,
                                     [](double v, const Keyframe& k) { return v < k.time; });
  const Keyframe& b = *next;
  const Keyframe& a = *(next - 1);
  // Returned verbatim at its own time: a + (b - a) * 1 is not always b in floating point, and
  // the test (and the board) should see the pose table's value, not a rounding of it.
  if (t == a.time) return a.targets;
  const double w = minimumJerk((t - a.time) / (b.time - a.time));
  std::vector<double> out(a.targets.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    const double lo = std::min(a.targets[j], b.targets[j]);
    const double hi = std::max(a.targets[j], b.targets[j]);
    // The clamp only guards against rounding: w in [0,1] keeps the blend between a and b.
    out[j] = std::min(hi, std::max(lo, a.targets[j] + (b.targets[j] - a.targets[j]) * w));
  }
  return out;
}

}  // namespace sign_hand::actuate
