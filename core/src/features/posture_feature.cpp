#include "sign_hand/features/posture_feature.h"

#include <stdexcept>

namespace sign_hand::core {

void ThesisDistanceFeature::compute(const HandFrame& f, double* out) const {
  for (int i = 0; i < kFingerCount; ++i) out[i] = (f.palm_position - f.fingers[i].tip_position).norm();
  for (int i = 0; i + 1 < kFingerCount; ++i)
    out[kFingerCount + i] = (f.fingers[i].tip_position - f.fingers[i + 1].tip_position).norm();
}

std::vector<std::string> postureFeatureNames() { return {ThesisDistanceFeature::kName}; }

std::unique_ptr<PostureFeature> makePostureFeature(const std::string& name) {
  if (name == ThesisDistanceFeature::kName) return std::make_unique<ThesisDistanceFeature>();
  std::string known;
  for (const auto& n : postureFeatureNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown posture feature '" + name + "' (known: " + known + ")");
}

}  // namespace sign_hand::core
