// One interface over every classifier the evaluation compares (thesis Tables 4.5-4.16 and
// 5.2-5.4): static svm / knn / anbc (PostureClassifier) and dynamic dtw / hmm
// (DtwClassifier, DhmmClassifier), all made through the classifier registry, so that the protocols,
// the parameter search and the rejection calibration are written once.
//
// Parameters are text (ClassifierParams, "key=value"); their keys, defaults and checks are the
// registry's (classifiers/classifier_registry.h, `--help` lists them):
//   svm:  C, kernel=linear|rbf, gamma (rbf only: exp(-gamma |x-y|^2) on the [-1,1]-scaled
//         features; default 1/dimension as libsvm), reject, seed. kernel=linear is the
//         project's SvmPostureClassifier (the thesis' choice); rbf runs libsvm's own
//         predictor, for the search's comparison only (no model file).
//   knn, anbc: the keys of makePostureClassifier.
//   dtw:  radius, smoothing, normalise=none|offset|znorm, templates=medoid|all, gamma,
//         null_rejection=0|1 (dtw_classifier.h).
//   hmm:  states, symbols, threshold, delta, downsample, restarts, seed, null_rejection
//         (dhmm_classifier.h).
//
// Rejection knob (what --calibrate sweeps): svm the probability threshold (reject), knn the
// null-rejection coefficient (null_coeff, with null rejection switched on), anbc its gamma,
// dtw its gamma, hmm its posterior threshold. Other rejection tests stay as configured.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/eval_data.h"

namespace sign_hand::eval {

struct EvalOutcome {
  int label = -1;  // index into the model's classes; -1 for no answer
  double confidence = 0.0;
  bool rejected = true;
  // The value of the model's calibration key (frr_calibration.h) at which this prediction is
  // just accepted; NaN if no value would accept it (another rejection test, no label).
  double accept_at = std::numeric_limits<double>::quiet_NaN();
};

struct FrrCalibration;

struct RejectionKnob {
  std::string key;      // the parameter it sets ("reject", "gamma", ...)
  std::string meaning;  // for tables: "SVM probability threshold"
  bool higher_rejects_more = true;
  std::vector<double> grid;  // the calibration's default sweep, ascending
};

class EvalModel {
 public:
  virtual ~EvalModel() = default;
  const std::string& classifier() const { return classifier_; }
  const core::ClassifierParams& params() const { return params_; }
  bool dynamic() const;
  // Throws std::invalid_argument for unusable data or data of the wrong kind.
  virtual void train(const EvalData& data) = 0;
  // Sample i of `data` (same kind as trained on). Not thread-safe (scratch memory).
  virtual EvalOutcome predict(const EvalData& data, std::size_t i) = 0;
  virtual std::vector<std::string> classNames() const = 0;
  virtual RejectionKnob rejectionKnob() const = 0;
  // Sets the knob's value on the trained model (k-NN: switches its null rejection on).
  virtual void setRejection(double value) = 0;
  // One line: classifier and every parameter in effect.
  virtual std::string describe() const = 0;
  // After train(): the self-calibrated rejection (rejection=calibrated, the default), and
  // what the training skipped (a class with too few rows), one message each.
  const FrrCalibration* calibration() const { return calibration_.get(); }
  const std::vector<std::string>& notes() const { return notes_; }

 protected:
  // The parameters to train with on `data`: params() with the calibration key set to the
  // value calibrated on `data` when the policy says so (records calibration()).
  core::ClassifierParams trainingParams(const EvalData& data);
  std::shared_ptr<const FrrCalibration> calibration_;
  std::vector<std::string> notes_;

  std::string classifier_;
  core::ClassifierParams params_;
};

// "svm", "knn", "anbc", "dtw", "hmm" (the registry's CLI names).
std::vector<std::string> evalClassifierNames();
// false for an unknown name.
bool isDynamicClassifier(const std::string& name);
// Throws std::invalid_argument for an unknown classifier, key or value. Accepts the
// registry's aliases ("dhmm"); classifier() is then the CLI name ("hmm").
std::unique_ptr<EvalModel> makeEvalModel(const std::string& classifier,
                                         const core::ClassifierParams& params = {});

}  // namespace sign_hand::eval
