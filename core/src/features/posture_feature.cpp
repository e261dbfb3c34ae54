#include "sign_hand/features/posture_feature.h"

#include <stdexcept>

#include "sign_hand/features/flexion_angle_feature.h"
#include "sign_hand/features/oriented_pose_feature.h"

namespace sign_hand::core {

void ThesisDistanceFeature::compute(const HandFrame& f, double* out) const {
  for (int i = 0; i < kFingerCount; ++i)
    out[i] = (f.palm_position - f.fingers[i].tip_position).norm();
  for (int i = 0; i + 1 < kFingerCount; ++i)
    out[kFingerCount + i] = (f.fingers[i].tip_position - f.fingers[i + 1].tip_position).norm();
}

double ScaledDistanceFeature::handSize(const HandFrame& f) {
  const auto& j = f.fingers[static_cast<int>(FingerType::kMiddle)].joints;
  double size = 0.0;
  for (int b = 0; b + 1 < kJointCount; ++b) size += (j[b + 1] - j[b]).norm();
  return size;
}

void ScaledDistanceFeature::compute(const HandFrame& f, double* out) const {
  ThesisDistanceFeature().compute(f, out);
  const double size = handSize(f);
  // A zero size (no joints: a caller that skipped validateFrame) gives non-finite values,
  // which StaticPostureRecogniser counts and drops instead of classifying.
  const double inv = 1.0 / size;
  for (int i = 0; i < kDimension; ++i) out[i] *= inv;
}

std::vector<std::string> postureFeatureNames() {
  return {ThesisDistanceFeature::kName, ScaledDistanceFeature::kName, FlexionAngleFeature::kName,
          OrientedPoseFeature::kName, OrientedPoseFeature::kSightlineName};
}

std::unique_ptr<PostureFeature> makePostureFeature(const std::string& name) {
  if (name == ThesisDistanceFeature::kName) return std::make_unique<ThesisDistanceFeature>();
  if (name == ScaledDistanceFeature::kName) return std::make_unique<ScaledDistanceFeature>();
  if (name == FlexionAngleFeature::kName) return std::make_unique<FlexionAngleFeature>();
  if (name == OrientedPoseFeature::kName) return std::make_unique<OrientedPoseFeature>();
  if (name == OrientedPoseFeature::kSightlineName)
    return std::make_unique<OrientedPoseFeature>(OrientedPoseFeature::Axes::kLineOfSight);
  std::string known;
  for (const auto& n : postureFeatureNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown posture feature '" + name + "' (known: " + known + ")");
}

}  // namespace sign_hand::core
