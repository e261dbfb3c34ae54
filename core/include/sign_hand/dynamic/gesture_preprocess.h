// Pre-processing of recorded dynamic gestures (thesis 5.2), one rule a function, each
// returning why it dropped a sample, so that every dropped recording can be reported (and,
// as the thesis asks, re-recorded).
//
//  1. Unusable frames at either end are dropped (dropInvalidEnds).
//  2. Runs of unusable frames inside the gesture are filled by linear interpolation between
//     the usable frames either side, every unit vector re-normalised; a run longer than 5
//     frames (1 s at the thesis' 5 frames per second) drops the sample
//     (interpolateInvalidRuns). The thesis writes the a-th of n missing frames as
//     a/n (A - B); the interpolation that meets both neighbours is A + a/(n+1) (B - A).
//  3. Motionless frames at the start and the end are trimmed (trimMotionless), as GRT's
//     TimeSeriesClassificationSampleTrimmer: the motion between consecutive frames is their
//     mean absolute difference, normalised by the sample's largest motion; the gesture runs
//     from the first to the last motion above the threshold (GRT: 0.1). GRT keeps frames
//     [first, last) of the motions' indices; here the frames bounding those motions are
//     kept, [first - 1, last]. Losing more than 30 % of the frames drops the sample.
//  4. Too short a sample is dropped (checkMinLength).
//  5. The hand must point "up" (checkHandUp): thesis 5.3 refuses gestures with another hand
//     orientation. With the device facing the signer, "up" is hand_direction ~ -z in the
//     Leap frame (msg/HandFrame.msg); the mean hand direction must lie within 45 degrees.
// preprocessGesture() applies them all in this order, after checkRawGesture() has refused
// malformed input (wrong dimension, empty, non-finite values in usable frames).
#pragma once

#include <array>
#include <string>

#include "sign_hand/dynamic/gesture_feature.h"
#include "sign_hand/dynamic/time_series.h"

namespace sign_hand::core {

enum class GestureDrop {
  kNone = 0,
  kWrongDimension,     // not the 21-D gesture feature, or frames and validity disagree
  kEmpty,              // no frames at all
  kNonFinite,          // NaN or infinity in a usable frame
  kAllInvalid,         // no usable frame
  kInvalidRunTooLong,  // an interior run of unusable frames longer than the maximum
  kNoMotion,           // nothing moves: no gesture to trim to
  kTrimmedTooMuch,     // trimming would remove more than the allowed fraction
  kTooShort,           // fewer frames than the minimum
  kHandNotUp,          // the hand does not point up
};
const char* gestureDropName(GestureDrop d);  // "invalid_run_too_long", ...

struct GestureCheck {
  GestureDrop drop = GestureDrop::kNone;
  std::string reason;  // human-readable, with the numbers ("interior run of 6 invalid frames
                       // at 12..17 > 5")
  bool ok() const { return drop == GestureDrop::kNone; }
};

struct TrimOptions {
  double motion_threshold = 0.1;   // fraction of the sample's largest frame-to-frame motion (GRT)
  double max_trim_fraction = 0.3;  // thesis: more than 30 % trimmed drops the sample
};

struct HandUpOptions {
  std::array<double, 3> up = {0.0, 0.0, -1.0};  // Leap frame, device facing the signer
  double max_angle_deg = 45.0;
};

struct GesturePreprocessOptions {
  int max_interior_invalid_run = 5;  // thesis: n > 5 drops the sample
  TrimOptions trim;
  int min_length = 10;  // frames after trimming
  bool check_hand_up = true;
  HandUpOptions hand_up;
};

// Structural checks; `dims` is the expected feature dimension.
GestureCheck checkRawGesture(const RawGesture& gesture, int dims = kGestureFeatureDimension);
// Rule 1. kAllInvalid when no frame is usable.
GestureCheck dropInvalidEnds(RawGesture* gesture);
// Rule 2. Expects usable end frames (rule 1 first; otherwise the runs at the ends are
// reported as kAllInvalid). unit_vectors: how many leading 3-D blocks of a frame are unit
// vectors to re-normalise after interpolation (kGestureUnitVectors for the 21-D feature).
GestureCheck interpolateInvalidRuns(RawGesture* gesture, int max_run,
                                    int unit_vectors = kGestureUnitVectors);
// Rule 3. trimmed_front / trimmed_back (optional) receive the frames removed at each end,
// also when the sample is dropped (what trimming would have removed).
GestureCheck trimMotionless(TimeSeries* series, const TrimOptions& options,
                            int* trimmed_front = nullptr, int* trimmed_back = nullptr);
// Rule 4.
GestureCheck checkMinLength(const TimeSeries& series, int min_length);
// Rule 5, on the 21-D feature's hand-direction values. angle_deg (optional) receives the
// angle between the mean hand direction and `up`.
GestureCheck checkHandUp(const TimeSeries& series, const HandUpOptions& options,
                         double* angle_deg = nullptr);

// All rules; on success *out is the pre-processed sample (left untouched on a drop).
GestureCheck preprocessGesture(const RawGesture& raw, const GesturePreprocessOptions& options,
                               TimeSeries* out);

}  // namespace sign_hand::core
