// Posture features: what the static classifier sees of a frame.
//
// "thesis_distances_9d" is thesis 4.3, eq. (1)-(2): five palm->fingertip distances
// D_p2f^i = |P_pal - P_fin^i| (thumb..pinky) followed by four adjacent-fingertip distances
// D_f2f^{i,i+1} = |P_fin^i - P_fin^{i+1}| (thumb-index, index-middle, middle-ring, ring-pinky),
// in metres (the thesis used millimetres; the SVM's [-1,1] scaling makes the unit immaterial).
//
// "scaled_distances_9d" is the same nine distances divided by the hand's size: the skeletal
// length of the middle finger (carpal -> MCP -> PIP -> DIP -> tip, summed bone by bone), which
// does not change with posture. It makes the feature dimensionless, so a model trained on
// adults still fits a child's hand (the thesis' millimetres grow with the hand).
//
// "flexion_angles_20d" (flexion_angle_feature.h): joint flexion and abduction angles in the
// palm's frame, radians; also independent of hand size.
//
// "oriented_pose_35d" and "sightline_pose_35d" (oriented_pose_feature.h): the angles and the
// scaled distances, plus the hand direction and palm normal in the device's axes or in those of
// the line of sight device -> palm (postures that differ only in where the hand points become
// separable).
//
// A model file records the feature's name and dimension, so a model is only ever fed the
// feature it was trained on.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sign_hand/frame.h"

namespace sign_hand::core {

class PostureFeature {
 public:
  virtual ~PostureFeature() = default;
  virtual std::string name() const = 0;
  virtual int dimension() const = 0;
  // Writes dimension() values to out.
  virtual void compute(const HandFrame& frame, double* out) const = 0;

  std::vector<double> compute(const HandFrame& frame) const {
    std::vector<double> v(static_cast<std::size_t>(dimension()));
    compute(frame, v.data());
    return v;
  }
};

class ThesisDistanceFeature : public PostureFeature {
 public:
  using PostureFeature::compute;  // keep the vector-returning overload visible
  static constexpr const char* kName = "thesis_distances_9d";
  static constexpr int kDimension = 9;
  std::string name() const override { return kName; }
  int dimension() const override { return kDimension; }
  void compute(const HandFrame& frame, double* out) const override;
};

class ScaledDistanceFeature : public PostureFeature {
 public:
  using PostureFeature::compute;
  static constexpr const char* kName = "scaled_distances_9d";
  static constexpr int kDimension = 9;
  std::string name() const override { return kName; }
  int dimension() const override { return kDimension; }
  void compute(const HandFrame& frame, double* out) const override;
  // The hand-size measure, m (middle finger's summed bone lengths).
  static double handSize(const HandFrame& frame);
};

// Names accepted by makePostureFeature (for parameter validation and help texts).
std::vector<std::string> postureFeatureNames();
// Throws std::invalid_argument naming the known features if name is unknown.
std::unique_ptr<PostureFeature> makePostureFeature(const std::string& name);

}  // namespace sign_hand::core
