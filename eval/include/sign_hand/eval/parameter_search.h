// Grid search of classifier parameters with cross-validation on the training data only
// (issue 4; thesis 4.6.3: "finding the best parameters setting by repeating experiments
// could be quite a time-consuming exercise").
//
// A grid is a union of products: each product lists, per key, the values to try, and every
// combination of them is one grid point (the SVM's RBF gamma exists only in the rbf product).
// Every point is scored by the same cross-validation of the training set: leave-subjects-out
// in `folds` subject groups (at most one per subject; two subjects give two folds), so that
// the score is always on people the fold did not train on; stratified k-fold only when asked
// (kfold), and a set of one subject without it is refused.
// The score is the pooled label accuracy: the fraction of samples given their own class,
// whether or not the rejection fired, because the rejection threshold is a separate choice
// (calibrated on held-out unknowns, rejection_calibration.h) and would otherwise dominate the
// search (a DTW template of 8 training samples sits behind a tight threshold). Ties go to
// the simpler model (a linear kernel over RBF, a larger k, a smaller C, a smaller RBF gamma),
// then to the higher accuracy with rejected samples counting as wrong (the thesis' measure),
// then to the earlier point. The fold models skip the rejection calibration (the score does
// not depend on it); the final model calibrates.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/eval/eval_data.h"

namespace sign_hand::eval {

struct GridProduct {
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
};
using ParamGrid = std::vector<GridProduct>;

// The default grids: svm C (linear) and C x gamma (rbf); knn k; anbc gamma; dtw radius x
// smoothing x normalisation; hmm states x symbols.
ParamGrid defaultParamGrid(const std::string& classifier);
// "k=1,3,5;scaling=0,1" -> one product. Throws std::invalid_argument for a malformed item.
GridProduct parseGridProduct(const std::string& text);
// Every grid point, each on top of `base` (grid values override base values).
std::vector<core::ClassifierParams> expandGrid(const core::ClassifierParams& base,
                                               const ParamGrid& grid);

struct SearchRow {
  core::ClassifierParams params;      // the grid point (base included)
  double label_accuracy_percent = 0;  // the score
  double accuracy_percent = 0;        // rejected samples count as wrong
  double us_per_sample = 0;
  std::size_t rejected = 0;
  std::size_t tested = 0;
  std::string error;  // non-empty if this point could not be trained
};

struct SearchResult {
  std::string classifier;
  std::string validation;         // e.g. "leave-subjects-out, 5 folds of 10 subjects"
  std::vector<std::string> keys;  // every key the grid varies, in first-seen order
  std::vector<SearchRow> rows;
  std::size_t best = 0;  // index into rows
  const core::ClassifierParams& bestParams() const { return rows.at(best).params; }
};

// The order above: true if `a` is to be chosen over `b`.
bool betterSearchRow(const SearchRow& a, const SearchRow& b);

// Throws std::invalid_argument if no grid point could be trained, or (without kfold) for
// fewer than 2 training subjects.
SearchResult searchParameters(const std::string& classifier, const core::ClassifierParams& base,
                              const ParamGrid& grid, const EvalData& train, int folds = 5,
                              unsigned seed = 1, int timing_passes = 1, bool kfold = false);

// Plain-text table: one row per grid point, the varied keys, label accuracy, accuracy, us,
// rejected; the chosen row marked with '*'.
std::string formatSearchTable(const SearchResult& result);

}  // namespace sign_hand::eval
