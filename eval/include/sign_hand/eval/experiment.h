// Testing a trained model and the evaluation protocols of issue 4 over EvalData:
//   hold-out            train on one set, test on another (the thesis: unseen test recordings)
//   leave-subjects-out  folds of whole subjects (cross_validation.h), so no test signer's
//                       hand was seen in training
//   k-fold              stratified folds of samples
// Results of several folds are pooled: one confusion matrix over every test sample, times
// averaged per sample.
//
// Timing follows the thesis (Tables 4.5, 5.2: the time to predict a class' test samples):
// each class' samples are predicted as one batch under a steady clock, `passes` times, and
// the fastest pass counts (the others were disturbed by the machine). Reported per sample.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/eval_model.h"
#include "sign_hand/eval/evaluation.h"

namespace sign_hand::eval {

struct TestResult {
  std::string classifier;
  std::string description;               // parameters in effect (EvalModel::describe)
  ConfusionMatrix matrix{{}};            // rows: the model's classes
  std::vector<double> class_us;          // per class: microseconds per sample
  std::vector<std::size_t> class_timed;  // per class: samples timed
  std::vector<EvalOutcome> outcomes;     // per test sample, in order
  std::vector<int> truth;                // per test sample, its class

  // Samples whose predicted label is their class, rejected or not, in percent: what the
  // classifier knows apart from whether its rejection (calibrated separately) fires.
  double labelAccuracyPercent() const;

  double usPerSample() const;  // over all timed samples
  // Adds another result over the same classes (a further fold).
  void pool(const TestResult& other);
};

// Predicts every sample of `test` (classes in the model's order).
TestResult testModel(EvalModel& model, const EvalData& test, int passes = 3);

enum class Protocol { kHoldout, kLeaveSubjectsOut, kKFold };
const char* protocolName(Protocol p);             // "holdout", "loso", "kfold"
Protocol parseProtocol(const std::string& name);  // throws std::invalid_argument

struct ProtocolOptions {
  Protocol protocol = Protocol::kHoldout;
  int folds = 5;      // loso: subject groups (0: one per subject); kfold: k
  unsigned seed = 1;  // kfold shuffling
  int passes = 3;     // timing passes
};

// How a fold's model is made from its training data: train with fixed parameters, or run a
// parameter search first (parameter_search.h). Returns the trained model.
using ModelMaker = std::function<std::unique_ptr<EvalModel>(const EvalData& train, int fold)>;

// Hold-out: trains on `train`, tests on `test`. loso / kfold: pools `train` and `test` (test
// may be empty) and cross-validates over the union. `on_fold` (optional) hears each fold.
TestResult runProtocol(
    const ModelMaker& make, const EvalData& train, const EvalData& test,
    const ProtocolOptions& options,
    const std::function<void(int fold, int folds, const TestResult&)>& on_fold = nullptr);

// The per-class table of thesis Tables 4.5 / 4.9 / 4.13 / 4.15 / 5.2 for several
// classifiers side by side: per class, accuracy % and microseconds per sample each.
std::string formatAccuracyTimeTable(const std::vector<TestResult>& results);

}  // namespace sign_hand::eval
