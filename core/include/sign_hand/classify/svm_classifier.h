// The thesis' static-posture classifier (4.4.3): a multi-class C-SVC through libsvm,
// one-vs-one, linear kernel, features scaled to [-1, 1] with the training min/max, C = 1,
// probability estimates, and rejection of predictions less probable than 0.8.
//
// Prediction runs on LinearOvoSvm (the model collapsed to one w.x + b per pair, scaling
// folded in), which matches libsvm's svm_predict / svm_predict_probability to rounding; the
// libsvm model itself is kept for saving and for the *WithLibsvm reference paths that the
// tests and the benchmark cross-check against.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sign_hand/classify/feature_scaling.h"
#include "sign_hand/classify/libsvm_model.h"
#include "sign_hand/classify/linear_ovo_svm.h"
#include "sign_hand/classify/posture_classifier.h"

namespace sign_hand::core {

struct SvmTrainingOptions {
  double C = 1.0;                    // thesis: C = 1
  double rejection_threshold = 0.8;  // thesis: reject below probability 0.8
  double tolerance = 1e-3;           // libsvm's stopping tolerance (-e), its default
  double cache_mb = 100.0;           // libsvm's kernel cache (-m), its default
  bool shrinking = true;             // libsvm's shrinking heuristic (-h), its default
  // libsvm fits the probability sigmoids on an internal 5-fold cross-validation whose folds
  // it draws with rand(); seeding it makes training reproducible.
  unsigned seed = 1;
};

class SvmPostureClassifier : public PostureClassifier {
 public:
  static constexpr const char* kType = "svm_linear_ovo";

  explicit SvmPostureClassifier(SvmTrainingOptions options = {});
  ~SvmPostureClassifier() override;

  std::string type() const override { return kType; }
  void train(const PostureDataset& data) override;
  Prediction predict(const double* features) const override;
  int predictLabel(const double* features) const override;
  void save(const std::string& path) const override;

  // Reads a model file written by save(); checks it against `expect`.
  // Throws ModelFileError "<file>:<line>: why".
  static std::unique_ptr<SvmPostureClassifier> load(const std::string& path,
                                                    const ModelExpectation& expect = {});
  // The same from a file already read (read with the raw section "libsvm").
  static std::unique_ptr<SvmPostureClassifier> load(const ModelFileReader& file,
                                                    const ModelExpectation& expect);

  // Free-form provenance saved with the model ([provenance] key value lines: training
  // files, pre-processing options, ...). Keys are single words; values are split into words.
  void setProvenance(std::vector<std::pair<std::string, std::string>> entries) {
    provenance_ = std::move(entries);
  }
  const std::vector<std::pair<std::string, std::string>>& provenance() const { return provenance_; }

  const SvmTrainingOptions& options() const { return options_; }
  std::size_t trainingSamples() const { return training_samples_; }
  const FeatureScaling& scaling() const { return scaling_; }
  const LinearOvoSvm& fast() const { return fast_; }
  // The libsvm model (trained on scaled features; labels are class indices). Requires trained().
  const svm_model& libsvmModel() const { return *model_; }

  // Reference paths through libsvm itself (scale, build nodes, svm_predict_probability /
  // svm_predict). They allocate; meant for cross-checks and benchmarks, not the frame loop.
  Prediction predictWithLibsvm(const double* features) const;
  int predictLabelWithLibsvm(const double* features) const;

 private:
  // Adopts libsvm text as the model (parsing it exactly as load() would, so a saved and
  // reloaded model predicts bit-identically to the one trained).
  void adoptLibsvmText(std::string text, const std::string& where);
  Prediction finish(int label, const double* probability) const;

  SvmTrainingOptions options_;
  std::size_t training_samples_ = 0;
  FeatureScaling scaling_;
  std::string libsvm_text_;
  LibsvmModelPtr model_;
  LinearOvoSvm fast_;
  std::vector<std::pair<std::string, std::string>> provenance_;
};

}  // namespace sign_hand::core
