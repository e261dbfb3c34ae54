// The fast per-frame evaluation of a linear one-vs-one libsvm model.
//
// With a linear kernel each pairwise decision function sum_k coef_k <sv_k, s(x)> - rho is a
// plain w.s(x) + b; folding the [-1,1] scaling s(x) = g*x + o in as well leaves
// w'.x + b' per pair. The weights are stored dimension-major (all pairs' weight for feature 0,
// then feature 1, ...) so the inner loop runs over contiguous pairs, eight at a time.
//
// Probabilities then follow libsvm 3.24's svm_predict_probability step by step: Platt's
// sigmoid per pair (sigmoid_predict, clamped to [1e-7, 1-1e-7]), the two-class shortcut,
// and multiclass_probability (Wu, Lin and Weng 2004, method 2) with the same initialisation,
// sweep order, stopping rule (max error < 0.005/k, at most max(100, k) iterations) and
// expression order, divisions replaced by reciprocal multiplications, so results agree with
// libsvm to rounding (tests: within 1e-9; measured ~1e-13). The label path reproduces
// svm_predict's vote, ties going to the class libsvm lists first.
// No allocation on either path: buffers are fixed-size on the stack (kMaxPostureClasses).
#pragma once

#include <vector>

#include "sign_hand/classify/prediction.h"

struct svm_model;

namespace sign_hand::core {

class FeatureScaling;

class LinearOvoSvm {
 public:
  // Pairs evaluated together in the decision loop (four SSE2 registers of two).
  static constexpr int kPairBlock = 8;

  LinearOvoSvm() = default;
  // `model` must be a C-SVC linear model with probability information, trained on features
  // scaled by `scaling`, whose labels are class indices 0..nr_class-1.
  // Throws std::invalid_argument otherwise.
  LinearOvoSvm(const svm_model& model, const FeatureScaling& scaling);

  int classCount() const { return classes_; }
  int dimension() const { return dimension_; }
  int pairCount() const { return pairs_; }

  // Pairwise decision values in libsvm's pair order (0v1, 0v2, ..., 1v2, ... in libsvm's
  // class order), from unscaled features.
  void decisionValues(const double* x, double* dec) const;
  // svm_predict's answer: the class index winning the one-vs-one vote.
  int predictLabel(const double* x) const;
  // svm_predict_probability's answer: writes classCount() probabilities indexed by class
  // index and returns the most probable class index.
  int predictProbability(const double* x, double* probability) const;

 private:
  int classes_ = 0;
  int dimension_ = 0;
  int pairs_ = 0;
  // The decisions of all pairs into dec (stride_ entries, 16-byte aligned; padding is 0).
  void paddedDecisionValues(const double* x, double* dec) const;

  int stride_ = 0;                             // pairs_ rounded up to kPairBlock
  std::vector<double> weight_;                 // [dimension][stride_]
  std::vector<double> bias_;                   // [stride_]
  std::vector<double> prob_a_, prob_b_;        // [pair], Platt's sigmoid parameters
  std::vector<int> pair_first_, pair_second_;  // [pair] -> libsvm class positions
  std::vector<int> class_index_;  // libsvm class position -> class index (model->label)
};

}  // namespace sign_hand::core
