// What `rosrun sign_hand evaluate` does (tools/evaluate.cpp parses the command line into
// EvaluateOptions): read training and test data, train and test one or more classifiers
// under a protocol, optionally search their parameters and calibrate their rejection, print
// the thesis-style tables, write the Markdown report and the figures.
//
// Output (stdout), per classifier: the model, per-class accuracy and prediction time (thesis
// Tables 4.5 / 4.9 / 4.13 / 4.15 / 5.2) with the thesis' figures where a thesis table
// matches, the confusion matrix (Tables 4.6-4.12 / 5.3-5.4); then, LAST, machine-readable
// lines:
//   accuracy_percent: X        (rejected test samples count as wrong)
//   predict_us_per_sample: Y
//   rejected: N
//   n_test: M
// With several classifiers, one such block per classifier, each preceded by
// "classifier: NAME", in the order given. A classifier that fails (too little data for it,
// ...) is reported ("NAME FAILED: why"; in the last lines "failed: why" instead of its
// block) and the others run on; runEvaluate throws only when every classifier failed.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/eval/eval_loader.h"
#include "sign_hand/eval/experiment.h"
#include "sign_hand/eval/parameter_search.h"

namespace sign_hand::eval {

struct EvaluateOptions {
  std::vector<std::string> train, test;  // data files (frame files or GRT files)
  EvalFileFormat format = EvalFileFormat::kAuto;
  std::vector<std::string> classifiers = {"svm"};
  // Parameters per classifier ("" applies to every classifier).
  std::vector<std::pair<std::string, core::ClassifierParams>> params;
  core::PostureDatasetOptions postures;  // feature, block size, static gate
  std::string set = "all";               // digits | letters | all (static postures)
  std::vector<std::string> classes;      // explicit classes (overrides set)
  ProtocolOptions protocol;
  // Parameter search (parameter_search.h); empty grids: the classifier's default grid.
  bool search = false;
  std::vector<GridProduct> grid;
  int search_folds = 5;
  bool search_kfold = false;  // validate the search by stratified k-fold, not by subjects
  // Rejection calibration (rejection_calibration.h), hold-out only.
  bool calibrate = false;
  std::vector<std::string> unknown;    // classes presented as unknowns (default: see .cpp)
  int validation_folds = 3;            // 1/N of the training subjects validate
  double max_far = -1.0;               // < 0: the balanced operating point
  std::vector<double> rejection_grid;  // empty: the knob's default sweep
  // Output.
  std::string name;             // experiment name (file names); default from thesis
  std::string thesis = "auto";  // thesis experiment key, "auto" or "none"
  std::string report;           // Markdown file to write ("" none)
  std::string figures;          // directory for PNGs ("" none)
  std::string summary;          // TSV to append one line per classifier ("" none)
  std::size_t max_messages = 10;
};

// Prints to `out`. Returns 0 on success. Throws std::invalid_argument for unusable options
// or data, FrameFileError / GrtFileError for unreadable files.
int runEvaluate(const EvaluateOptions& options, FILE* out);

// The thesis experiment a run corresponds to: mode from the subjects ("robot..." -> rri,
// else hri) and the set; "gestures" for dynamic data; "" for none.
std::string inferThesisExperiment(const EvalData& data, const std::string& set,
                                  const std::vector<std::string>& classes);

}  // namespace sign_hand::eval
