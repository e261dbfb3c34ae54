// The interface every static-posture classifier implements (thesis 4.4: SVM now; k-NN, ANBC
// and DTW-based classifiers later). The loader the nodes and tools call,
// loadPostureClassifier, is in sign_hand/classifiers/classifier_registry.h.
//
// A classifier is trained on a PostureDataset, predicts from one feature vector, and saves
// itself to a model file (model_file.h) that records the feature it expects, so a model is
// never fed a feature it was not trained on.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/classify/model_header.h"  // ModelExpectation
#include "sign_hand/classify/prediction.h"

namespace sign_hand::core {

struct PostureDataset;

class PostureClassifier {
 public:
  virtual ~PostureClassifier() = default;

  // Model type as written to the model file ("svm_linear_ovo").
  virtual std::string type() const = 0;
  // Replaces any previous model. Throws std::invalid_argument for unusable data (empty,
  // a class without samples, too many classes, non-finite values).
  virtual void train(const PostureDataset& data) = 0;
  // features: featureDimension() values of the model's feature. Does not allocate.
  // Non-finite features are no posture: label -1, rejected, probabilities 0.
  virtual Prediction predict(const double* features) const = 0;
  // The label alone (no probabilities), for when only the class is needed; may differ from
  // predict().label on near ties, as libsvm's vote and probability argmax do. -1 for
  // non-finite features.
  virtual int predictLabel(const double* features) const = 0;
  // Writes the model file atomically (temporary file + rename).
  virtual void save(const std::string& path) const = 0;

  bool trained() const { return !class_names_.empty(); }
  const std::vector<std::string>& classNames() const { return class_names_; }
  int classCount() const { return static_cast<int>(class_names_.size()); }
  const std::string& featureName() const { return feature_name_; }
  int featureDimension() const { return feature_dimension_; }
  const std::string& featureUnits() const { return feature_units_; }
  // A prediction whose confidence is below this is flagged rejected (thesis 4.4.3: 0.8).
  double rejectionThreshold() const { return rejection_threshold_; }
  // Throws std::invalid_argument unless 0 <= threshold <= 1.
  void setRejectionThreshold(double threshold);
  // How the threshold was chosen (saved with the model; model_header.h).
  const RejectionCalibration& rejectionCalibration() const { return rejection_calibration_; }
  void setRejectionCalibration(RejectionCalibration c) { rejection_calibration_ = std::move(c); }

 protected:
  std::vector<std::string> class_names_;
  std::string feature_name_;
  int feature_dimension_ = 0;
  std::string feature_units_;
  double rejection_threshold_ = 0.8;
  RejectionCalibration rejection_calibration_;
};

// The training set without the classes that have fewer than `min_rows` rows (anbc needs 2
// for a variance): classes and their order otherwise kept, labels renumbered. `skipped`
// gets one message per class left out ("class c skipped: 1 row, anbc needs at least 2").
PostureDataset skipSparseClasses(const PostureDataset& data, std::size_t min_rows,
                                 const std::string& who, std::vector<std::string>* skipped);

// Checks a training set for `who` ("k-NN training"): rows, 2..kMaxPostureClasses classes,
// labels in range, a finite row-major matrix of the stated dimension (1..1024), and at least
// `min_per_class` rows in every class. Throws std::invalid_argument naming the problem.
void checkPostureTrainingData(const PostureDataset& data, const std::string& who,
                              std::size_t min_per_class = 1);

}  // namespace sign_hand::core
