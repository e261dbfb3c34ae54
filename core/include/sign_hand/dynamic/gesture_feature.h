// The dynamic-gesture feature of thesis 5.3, "gesture_directions_21d": per frame the five
// distal-phalanx directions (Finger::direction, thumb to pinky, 15 values), the palm normal
// (3) and the hand direction (3). All seven are unit vectors; the hand direction is also what
// the hand-up check (gesture_preprocess.h) looks at.
#pragma once

#include <vector>

#include "sign_hand/dynamic/time_series.h"
#include "sign_hand/frame.h"
#include "sign_hand/preprocess/frame_validation.h"

namespace sign_hand::core {

constexpr const char* kGestureFeatureName = "gesture_directions_21d";
constexpr int kGestureFeatureDimension = 21;
constexpr int kGestureUnitVectors = 7;    // the feature is seven 3-D unit vectors
constexpr int kPalmNormalOffset = 15;     // values 15..17
constexpr int kHandDirectionOffset = 18;  // values 18..20

// Writes kGestureFeatureDimension values.
void gestureFeature(const HandFrame& frame, double* out);

// A recorded gesture before pre-processing: one feature frame per HandFrame, and per frame
// whether (and why not) it is usable. Unusable frames hold zeros in `features`.
struct RawGesture {
  TimeSeries features;
  std::vector<FrameDefect> defects;  // kNone: usable

  int length() const { return static_cast<int>(defects.size()); }
  bool usable(int t) const { return defects[t] == FrameDefect::kNone; }
};

// Frames in recording order. A frame is usable when validateFrame finds no defect.
RawGesture rawGestureFromFrames(const std::vector<HandFrame>& frames,
                                const ValidationOptions& options = {});

}  // namespace sign_hand::core
