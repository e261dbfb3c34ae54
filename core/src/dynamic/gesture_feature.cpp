#include "sign_hand/dynamic/gesture_feature.h"

namespace sign_hand::core {

void gestureFeature(const HandFrame& frame, double* out) {
  for (int f = 0; f < kFingerCount; ++f)
    for (int k = 0; k < 3; ++k) out[3 * f + k] = frame.fingers[f].direction[k];
  for (int k = 0; k < 3; ++k) {
    out[kPalmNormalOffset + k] = frame.palm_normal[k];
    out[kHandDirectionOffset + k] = frame.hand_direction[k];
  }
}

RawGesture rawGestureFromFrames(const std::vector<HandFrame>& frames,
                                const ValidationOptions& options) {
  RawGesture g;
  g.features = TimeSeries(static_cast<int>(frames.size()), kGestureFeatureDimension);
  g.defects.resize(frames.size());
  for (std::size_t t = 0; t < frames.size(); ++t) {
    g.defects[t] = validateFrame(frames[t], options);
    if (g.defects[t] == FrameDefect::kNone)
      gestureFeature(frames[t], g.features.frame(static_cast<int>(t)));
  }
  return g;
}

}  // namespace sign_hand::core
