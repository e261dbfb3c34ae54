// k-nearest-neighbour posture classifier (thesis 4.4.2, GRT's KNN): the training set is the
// model; a query is labelled by the majority of its k nearest training rows (Euclidean).
//
// - k: GRT's default, 10. The thesis used GRT's k-NN and does not state k (its Figure 4.4
//   illustrates k = 4), so the toolkit default is the best reading of what it ran.
// - Search: one pass over a contiguous row-major matrix of the (optionally scaled) training
//   rows, keeping the k best in a fixed-size sorted insertion array on the stack: nothing is
//   copied or allocated per query. Equal distances keep the earlier training row.
// - Vote and confidence (GRT style): probability[c] = (neighbours of class c) / k; the
//   confidence is the winner's fraction of the k votes. A tie in votes goes to the class
//   whose tied neighbours have the smaller summed distance, then to the lower class index.
// - Rejection: confidence below rejectionThreshold(); and, with null rejection on, GRT's
//   distance test: the mean distance of the winner's neighbours above that class'
//   threshold mu_c + null_coeff * sigma_c, where mu_c, sigma_c are the mean and standard
//   deviation of that quantity over the training rows the model assigns to c (computed
//   leave-one-out: a training row is not its own neighbour, unlike GRT, whose training rows
//   find themselves at distance 0 and so give a too-tight threshold).
// - Scaling (optional, GRT's useScaling): features mapped to [-1, 1] with the training
//   min/max (feature_scaling.h) before the distance.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sign_hand/classify/feature_scaling.h"
#include "sign_hand/classify/posture_classifier.h"

namespace sign_hand::core {

// Upper bound on k: the partial selection lives in a stack array of this size.
constexpr int kKnnMaxK = 128;

struct KnnOptions {
  int k = 10;                        // GRT KNN default (see above)
  bool scaling = false;              // GRT default: no scaling (features share units)
  bool null_rejection = false;       // GRT default off; see the distance test above
  double null_coeff = 10.0;          // GRT's nullRejectionCoeff default
  double rejection_threshold = 0.8;  // vote fraction below which a prediction is rejected
};

class KnnClassifier : public PostureClassifier {
 public:
  static constexpr const char* kType = "knn";

  // Throws std::invalid_argument for k outside 1..kKnnMaxK, a negative null_coeff or a
  // rejection threshold outside [0, 1].
  explicit KnnClassifier(KnnOptions options = {});

  std::string type() const override { return kType; }
  // Throws std::invalid_argument for unusable data (empty, < 2 or > kMaxPostureClasses
  // classes, a class without rows, non-finite values, fewer rows than k).
  void train(const PostureDataset& data) override;
  Prediction predict(const double* features) const override;
  int predictLabel(const double* features) const override;
  void save(const std::string& path) const override;

  // Reads a model file written by save(); throws ModelFileError "<file>:<line>: why".
  static std::unique_ptr<KnnClassifier> load(const std::string& path,
                                             const ModelExpectation& expect = {});
  // The same from a file already read (read with the raw section "rows").
  static std::unique_ptr<KnnClassifier> load(const ModelFileReader& file,
                                             const ModelExpectation& expect);

  const KnnOptions& options() const { return options_; }
  std::size_t trainingSamples() const { return labels_.size(); }
  // The training rows as given (row-major, featureDimension() each) and their class indices.
  const std::vector<double>& trainingRows() const { return rows_; }
  const std::vector<int>& trainingLabels() const { return labels_; }
  // Per class: the null-rejection distance threshold (0 when null rejection is off).
  const std::vector<double>& nullThresholds() const { return null_thresholds_; }
  // Turns the distance test on or off and sets its coefficient, e.g. to calibrate it on
  // held-out data; the leave-one-out statistics are computed on first use (O(rows^2)).
  // Throws std::invalid_argument for a negative or non-finite coefficient.
  void setNullRejection(bool on, double coeff);
  // For tests and calibration: the prediction plus the mean distance of the winner's
  // neighbours (in scaled units when scaling), the quantity the null rejection tests.
  Prediction predictWithDistance(const double* features, double* winner_distance) const;

 private:
  // The vote over the k nearest rows of `query` (already scaled), skipping row `skip`
  // (-1: none). Writes per-class votes and summed distances; returns the winner.
  int vote(const double* query, long skip, double* votes, double* distance_sum) const;
  // The same for an unscaled feature vector (scaled first when the model scales).
  int voteUnscaled(const double* features, double* votes, double* distance_sum) const;
  void computeNullStatistics();
  void updateNullThresholds();
  Prediction classify(const double* features, double* winner_distance) const;

  const std::vector<double>& searchRows() const { return options_.scaling ? scaled_rows_ : rows_; }

  KnnOptions options_;
  FeatureScaling scaling_;                    // used only when options_.scaling
  std::vector<double> rows_;                  // training rows as given, row-major (saved)
  std::vector<double> scaled_rows_;           // the same, scaled (only when options_.scaling)
  std::vector<int> labels_;                   // per row, class index
  std::vector<double> null_mu_, null_sigma_;  // per class, leave-one-out statistics
  std::vector<double> null_thresholds_;       // null_mu_ + null_coeff * null_sigma_
};

}  // namespace sign_hand::core
