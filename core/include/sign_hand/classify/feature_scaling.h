// Per-feature linear scaling to [-1, 1] (thesis 4.4.3), libsvm's svm-scale convention:
//   scaled = lower + (upper - lower) * (x - min) / (max - min)
// with min/max taken from the training data and stored in the model. A feature that was
// constant in training (max == min) carries no information and scales to 0, as svm-scale
// leaves it out of the sparse vector. Values outside the training range scale beyond [-1, 1].
#pragma once

#include <cstddef>
#include <vector>

namespace sign_hand::core {

class FeatureScaling {
 public:
  static constexpr double kLower = -1.0;
  static constexpr double kUpper = 1.0;

  FeatureScaling() = default;
  // Throws std::invalid_argument on size mismatch, non-finite values or min > max.
  FeatureScaling(std::vector<double> min, std::vector<double> max);
  // Min/max over `rows` row-major vectors of `dimension` values.
  static FeatureScaling fit(const double* rows, std::size_t count, int dimension);

  int dimension() const { return static_cast<int>(min_.size()); }
  const std::vector<double>& min() const { return min_; }
  const std::vector<double>& max() const { return max_; }
  // scaled = gain(d) * x + offset(d): the affine form the fast SVM folds into its weights.
  double gain(int d) const { return gain_[d]; }
  double offset(int d) const { return offset_[d]; }

  double scale(int d, double x) const { return gain_[d] * x + offset_[d]; }
  void apply(const double* in, double* out) const;

 private:
  std::vector<double> min_, max_, gain_, offset_;
};

}  // namespace sign_hand::core
