#include "sign_hand/dynamic/gesture_preprocess.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace sign_hand::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

GestureCheck drop(GestureDrop d, std::string reason) { return GestureCheck{d, std::move(reason)}; }

// Keeps frames [first, last] of a raw gesture.
void keepRange(RawGesture* g, int first, int last) {
  const int d = g->features.dims;
  g->features.data.erase(g->features.data.begin() + static_cast<std::ptrdiff_t>(last + 1) * d,
                         g->features.data.end());
  g->features.data.erase(g->features.data.begin(),
                         g->features.data.begin() + static_cast<std::ptrdiff_t>(first) * d);
  g->defects.erase(g->defects.begin() + last + 1, g->defects.end());
  g->defects.erase(g->defects.begin(), g->defects.begin() + first);
}

}  // namespace

const char* gestureDropName(GestureDrop d) {
  switch (d) {
    case GestureDrop::kNone:
      return "none";
    case GestureDrop::kWrongDimension:
      return "wrong_dimension";
    case GestureDrop::kEmpty:
      return "empty";
    case GestureDrop::kNonFinite:
      return "non_finite";
    case GestureDrop::kAllInvalid:
      return "all_invalid";
    case GestureDrop::kInvalidRunTooLong:
      return "invalid_run_too_long";
    case GestureDrop::kNoMotion:
      return "no_motion";
    case GestureDrop::kTrimmedTooMuch:
      return "trimmed_too_much";
    case GestureDrop::kTooShort:
      return "too_short";
    case GestureDrop::kHandNotUp:
      return "hand_not_up";
  }
  return "unknown";
}

GestureCheck checkRawGesture(const RawGesture& g, int dims) {
  if (g.features.dims != dims)
    return drop(
        GestureDrop::kWrongDimension,
        std::to_string(g.features.dims) + " values per frame, expected " + std::to_string(dims));
  if (g.features.length() != g.length() ||
      g.features.data.size() !=
          static_cast<std::size_t>(g.length()) * static_cast<std::size_t>(dims))
    return drop(GestureDrop::kWrongDimension, "feature frames and validity flags differ in number");
  if (g.length() == 0) return drop(GestureDrop::kEmpty, "no frames");
  for (int t = 0; t < g.length(); ++t) {
    if (!g.usable(t)) continue;
    const double* f = g.features.frame(t);
    for (int k = 0; k < dims; ++k)
      if (!std::isfinite(f[k]))
        return drop(GestureDrop::kNonFinite, "non-finite value in frame " + std::to_string(t));
  }
  return {};
}

GestureCheck dropInvalidEnds(RawGesture* g) {
  int first = 0, last = g->length() - 1;
  while (first <= last && !g->usable(first)) ++first;
  while (last >= first && !g->usable(last)) --last;
  if (first > last)
    return drop(GestureDrop::kAllInvalid,
                "none of " + std::to_string(g->length()) + " frames is usable");
  keepRange(g, first, last);
  return {};
}

GestureCheck interpolateInvalidRuns(RawGesture* g, int max_run, int unit_vectors) {
  const int n = g->length();
  const int d = g->features.dims;
  if (n == 0 || !g->usable(0) || !g->usable(n - 1))
    return drop(GestureDrop::kAllInvalid,
                "the first or last frame is unusable (drop the ends first)");
  int t = 1;
  while (t < n) {
    if (g->usable(t)) {
      ++t;
      continue;
    }
    const int start = t;
    while (!g->usable(t)) ++t;  // stops: the last frame is usable
    const int run = t - start;
    if (run > max_run)
      return drop(GestureDrop::kInvalidRunTooLong,
                  "interior run of " + std::to_string(run) + " unusable frames at " +
                      std::to_string(start) + ".." + std::to_string(t - 1) + " > " +
                      std::to_string(max_run));
    const double* a = g->features.frame(start - 1);
    const double* b = g->features.frame(t);
    for (int i = 1; i <= run; ++i) {
      double* f = g->features.frame(start - 1 + i);
      const double w = static_cast<double>(i) / (run + 1);
      for (int k = 0; k < d; ++k) f[k] = a[k] + w * (b[k] - a[k]);
      for (int v = 0; v < unit_vectors && 3 * v + 2 < d; ++v) {
        double* u = f + 3 * v;
        const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        if (norm > 1e-12)  // opposite neighbours interpolate through 0: leave that as it is
          for (int k = 0; k < 3; ++k) u[k] /= norm;
      }
      g->defects[start - 1 + i] = FrameDefect::kNone;
    }
  }
  return {};
}

GestureCheck trimMotionless(TimeSeries* s, const TrimOptions& o, int* trimmed_front,
                            int* trimmed_back) {
  const int n = s->length();
  const int d = s->dims;
  if (trimmed_front) *trimmed_front = 0;
  if (trimmed_back) *trimmed_back = 0;
  if (n < 2) return drop(GestureDrop::kNoMotion, "fewer than two frames: no motion to find");
  std::vector<double> motion(n, 0.0);  // motion[t]: between frames t - 1 and t
  double largest = 0.0;
  for (int t = 1; t < n; ++t) {
    for (int k = 0; k < d; ++k) motion[t] += std::fabs(s->frame(t)[k] - s->frame(t - 1)[k]);
    motion[t] /= d;
    largest = std::max(largest, motion[t]);
  }
  if (!(largest > 0.0)) return drop(GestureDrop::kNoMotion, "no frame differs from the one before");
  int first = 1, last = n - 1;
  while (first < n && !(motion[first] / largest > o.motion_threshold)) ++first;
  while (last > first && !(motion[last] / largest > o.motion_threshold)) --last;
  // Keep the frames that bound the moving steps: [first - 1, last].
  const int front = first - 1, back = n - 1 - last;
  if (trimmed_front) *trimmed_front = front;
  if (trimmed_back) *trimmed_back = back;
  const int allowed = static_cast<int>(std::floor(o.max_trim_fraction * n + 1e-9));
  if (front + back > allowed)
    return drop(GestureDrop::kTrimmedTooMuch,
                "trimming " + std::to_string(front + back) + " of " + std::to_string(n) +
                    " motionless frames exceeds the allowed " + std::to_string(allowed));
  s->data.erase(s->data.begin() + static_cast<std::ptrdiff_t>(last + 1) * d, s->data.end());
  s->data.erase(s->data.begin(), s->data.begin() + static_cast<std::ptrdiff_t>(front) * d);
  return {};
}

GestureCheck checkMinLength(const TimeSeries& s, int min_length) {
  if (s.length() < min_length)
    return drop(GestureDrop::kTooShort, std::to_string(s.length()) + " frames, at least " +
                                            std::to_string(min_length) + " needed");
  return {};
}

GestureCheck checkHandUp(const TimeSeries& s, const HandUpOptions& o, double* angle_deg) {
  if (s.dims != kGestureFeatureDimension)
    return drop(GestureDrop::kWrongDimension, "the hand-up check needs the 21-D gesture feature");
  if (s.length() == 0) return drop(GestureDrop::kEmpty, "no frames");
  double mean[3] = {0.0, 0.0, 0.0};
  for (int t = 0; t < s.length(); ++t)
    for (int k = 0; k < 3; ++k) mean[k] += s.frame(t)[kHandDirectionOffset + k];
  const double mn = std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
  const double un = std::sqrt(o.up[0] * o.up[0] + o.up[1] * o.up[1] + o.up[2] * o.up[2]);
  if (!(un > 0.0)) return drop(GestureDrop::kHandNotUp, "the 'up' vector is zero");
  if (!(mn > 1e-9)) return drop(GestureDrop::kHandNotUp, "the hand direction averages to zero");
  const double cosine = (mean[0] * o.up[0] + mean[1] * o.up[1] + mean[2] * o.up[2]) / (mn * un);
  const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / kPi;
  if (angle_deg) *angle_deg = angle;
  if (angle > o.max_angle_deg)
    return drop(GestureDrop::kHandNotUp, "mean hand direction is " + std::to_string(angle) +
                                             " deg from up, more than " +
                                             std::to_string(o.max_angle_deg));
  return {};
}

GestureCheck preprocessGesture(const RawGesture& raw, const GesturePreprocessOptions& o,
                               TimeSeries* out) {
  GestureCheck c = checkRawGesture(raw);
  if (!c.ok()) return c;
  RawGesture g = raw;
  if (!(c = dropInvalidEnds(&g)).ok()) return c;
  if (!(c = interpolateInvalidRuns(&g, o.max_interior_invalid_run)).ok()) return c;
  TimeSeries s = std::move(g.features);
  if (!(c = trimMotionless(&s, o.trim)).ok()) return c;
  if (!(c = checkMinLength(s, o.min_length)).ok()) return c;
  if (o.check_hand_up && !(c = checkHandUp(s, o.hand_up)).ok()) return c;
  *out = std::move(s);
  return {};
}

}  // namespace sign_hand::core
