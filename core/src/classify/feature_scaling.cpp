#include "sign_hand/classify/feature_scaling.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sign_hand::core {

FeatureScaling::FeatureScaling(std::vector<double> min, std::vector<double> max)
    : min_(std::move(min)), max_(std::move(max)) {
  if (min_.size() != max_.size() || min_.empty())
    throw std::invalid_argument("feature scaling: min and max need the same, non-zero size");
  gain_.resize(min_.size());
  offset_.resize(min_.size());
  for (std::size_t d = 0; d < min_.size(); ++d) {
    if (!std::isfinite(min_[d]) || !std::isfinite(max_[d]) || min_[d] > max_[d])
      throw std::invalid_argument("feature scaling: feature " + std::to_string(d) +
                                  " needs finite min <= max");
    const double range = max_[d] - min_[d];
    if (range > 0.0) {
      gain_[d] = (kUpper - kLower) / range;
      offset_[d] = kLower - gain_[d] * min_[d];
    } else {
      gain_[d] = 0.0;  // constant in training: no information, scaled to 0
      offset_[d] = 0.0;
    }
    if (!std::isfinite(gain_[d]) || !std::isfinite(offset_[d]))
      throw std::invalid_argument("feature scaling: feature " + std::to_string(d) +
                                  " range too small to scale");
  }
}

FeatureScaling FeatureScaling::fit(const double* rows, std::size_t count, int dimension) {
  if (count == 0 || dimension <= 0) throw std::invalid_argument("feature scaling: no data to fit");
  std::vector<double> lo(dimension, std::numeric_limits<double>::infinity());
  std::vector<double> hi(dimension, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < dimension; ++d) {
      const double v = rows[i * dimension + d];
      if (v < lo[d]) lo[d] = v;
      if (v > hi[d]) hi[d] = v;
    }
  return FeatureScaling(std::move(lo), std::move(hi));
}

void FeatureScaling::apply(const double* in, double* out) const {
  for (std::size_t d = 0; d < gain_.size(); ++d) out[d] = gain_[d] * in[d] + offset_[d];
}

}  // namespace sign_hand::core
