// Adaptive Naive Bayes Classifier (thesis 4.4.1; GRT's ANBC, Gillian et al. 2011).
//
// Model, per class c and dimension j: a Gaussian N(mu_cj, sigma_cj) fitted to the class'
// training rows (sample standard deviation, n - 1). The class log-likelihood of x is the
// weighted sum
//     L_c(x) = sum_j w_cj * log N(x_j; mu_cj, sigma_cj)
// with weights w_cj >= 0 (default 1; 0 leaves a dimension out). GRT writes log(w * N), which
// only adds log(w) per dimension; the weight as a multiplier of the log-density is what
// lets a weight make a dimension count more, which is the thesis' stated use (4.4.1: weight
// the dimensions that separate two similar postures).
//
// Probabilities (thesis eq. 4-7, equal priors 1/K): P(c|x) = exp(L_c) / sum_i exp(L_i),
// computed with the maximum subtracted so that far-off inputs do not underflow to 0/0.
// The prediction is the most probable class; confidence = P(winner|x).
//
// Null rejection (GRT nullRejectionCoeff = gamma): per class, the threshold is
// mean - gamma * stddev of L_c over the class' own training rows; a prediction whose L_winner
// is below its class threshold is rejected. The confidence test (rejectionThreshold())
// applies as well: a prediction is rejected if either says so.
//
// A zero training deviation (a dimension constant in a class) is floored to 1e-3 of that
// dimension's deviation over all training rows (or 1e-12 if that is 0 too): GRT's fixed 0.1
// would be 10 cm for our metre-valued features.
//
// Adaptive mode (thesis 4.4.1/4.5): a ring buffer of the latest `buffer_size` accepted
// predictions (feature vector + predicted class; the oldest drops out when full).
// adapt() refits every class' Gaussians and its null-rejection threshold on the union of
// the original training rows and the buffered rows predicted as that class: the training
// data anchors the model, the buffer adds the recent signer's postures with the same weight
// per row. A wrong accepted prediction therefore pulls the wrong class toward it, which is
// the drift the thesis warns of (4.6.3); a buffer small against the training set limits it.
// predictAndAdapt() buffers accepted predictions and, with adapt_every > 0, calls adapt()
// after every adapt_every new entries. predict() itself stays const and never adapts.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sign_hand/classify/feature_scaling.h"
#include "sign_hand/classify/posture_classifier.h"

namespace sign_hand::core {

struct AnbcOptions {
  bool null_rejection = true;        // per-class log-likelihood thresholds (above)
  double gamma = 10.0;               // GRT's nullRejectionCoeff default
  bool scaling = false;              // GRT's useScaling default (features scaled to [-1, 1])
  double rejection_threshold = 0.8;  // posterior below which a prediction is rejected
  int buffer_size = 0;               // adaptive ring buffer capacity; 0: not adaptive
  int adapt_every = 0;               // predictAndAdapt retrains after this many; 0: never
};

class AnbcClassifier : public PostureClassifier {
 public:
  static constexpr const char* kType = "anbc";

  // Throws std::invalid_argument for a negative gamma, buffer_size or adapt_every, or a
  // rejection threshold outside [0, 1].
  explicit AnbcClassifier(AnbcOptions options = {});

  std::string type() const override { return kType; }
  // A class needs 2 rows (a variance); classifier_registry's minRowsPerClass("anbc").
  static constexpr std::size_t kMinRowsPerClass = 2;

  // A class with fewer than kMinRowsPerClass rows is skipped, as the tools and evaluate skip
  // it (skipSparseClasses): classNames() then lacks it, so map labels by name, and
  // skippedClasses() names it ("class c skipped: 1 row, anbc needs at least 2"). Throws
  // std::invalid_argument for unusable data (empty, > kMaxPostureClasses classes, fewer than
  // 2 classes left with 2 rows, naming the skipped ones; bad labels, non-finite values). Keeps
  // per-class weights already set if the class count and dimension match, else resets them to 1.
  // Clears the buffer.
  void train(const PostureDataset& data) override;
  // What the last train() skipped, one message per class (empty: nothing).
  const std::vector<std::string>& skippedClasses() const { return skipped_; }
  Prediction predict(const double* features) const override;
  int predictLabel(const double* features) const override;
  void save(const std::string& path) const override;

  static std::unique_ptr<AnbcClassifier> load(const std::string& path,
                                              const ModelExpectation& expect = {});
  // The same from a file already read (read with the raw section "rows").
  static std::unique_ptr<AnbcClassifier> load(const ModelFileReader& file,
                                              const ModelExpectation& expect);

  // The weighted log-likelihood L_c(x) of each class (classCount() values into `out`).
  void logLikelihoods(const double* features, double* out) const;

  // Per-class weights (featureDimension() values, each finite and >= 0, not all 0).
  // Recomputes the class' null-rejection threshold. Throws std::invalid_argument.
  void setWeights(int label, const std::vector<double>& weights);
  const std::vector<double>& weights(int label) const { return weights_[label]; }
  const std::vector<double>& mean(int label) const { return mu_[label]; }
  const std::vector<double>& sigma(int label) const { return sigma_[label]; }
  double nullThreshold(int label) const { return threshold_[label]; }
  // Changes gamma and recomputes the thresholds from the stored training statistics.
  void setGamma(double gamma);

  // Adaptive mode (see above).
  Prediction predictAndAdapt(const double* features);
  // Adds one labelled row to the ring buffer (oldest out when full); no-op if buffer_size 0.
  void bufferSample(const double* features, int label);
  // Refits the class models from training rows + buffer. Returns the buffered rows used.
  std::size_t adapt();
  std::size_t bufferedSamples() const { return buffer_count_; }

  const AnbcOptions& options() const { return options_; }
  std::size_t trainingSamples() const { return train_labels_.size(); }
  // The training rows the refit starts from (unscaled, row-major) and their class indices.
  const std::vector<double>& trainingRows() const { return train_rows_; }
  const std::vector<int>& trainingLabels() const { return train_labels_; }

 private:
  void fit();  // mu, sigma, log-likelihood stats and thresholds from training rows + buffer
  void fitThreshold(int c);
  double classLogLikelihood(int c, const double* scaled) const;
  void prepare(const double* features, double* scaled) const;

  AnbcOptions options_;
  FeatureScaling scaling_;
  std::vector<double> train_rows_;  // original training rows (unscaled), row-major
  std::vector<int> train_labels_;
  std::vector<std::vector<double>> mu_, sigma_, weights_;  // [class][dimension]
  std::vector<double> ll_mean_, ll_std_, threshold_;       // [class]
  // Precomputed per class/dimension: log(sigma * sqrt(2 pi)) and 1 / (2 sigma^2).
  std::vector<double> log_norm_, inv_two_var_;
  // Ring buffer (capacity options_.buffer_size): rows and labels.
  std::vector<double> buffer_rows_;
  std::vector<int> buffer_labels_;
  std::size_t buffer_next_ = 0, buffer_count_ = 0, since_adapt_ = 0;
  std::vector<std::string> skipped_;  // by the last train()
};

}  // namespace sign_hand::core
