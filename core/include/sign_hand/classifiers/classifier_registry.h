// The one table of every classifier: static postures (svm, knn, anbc; classify/) and dynamic
// gestures (dtw, hmm; dynamic/). A row holds its CLI name, the [model] type its files carry,
// its name in reports, the keys it takes (ClassifierParams "key=value") with their defaults,
// checks and docs, how to make one from keys and how to load one from a parsed model file.
// The factory, the model loader, eval/, the tools and their --help all read this table, so a
// classifier is added, renamed or given a key here only. This area sits above classify/ and
// dynamic/ (it includes both; neither includes it).
//
//   CLI name  model type      report   keys
//   svm       svm_linear_ovo  SVM      C kernel gamma reject seed
//   knn       knn             k-NN     k scaling null_rejection null_coeff reject
//   anbc      anbc            ANBC     gamma null_rejection scaling buffer adapt_every reject
//   dtw       nd_dtw          ND-DTW   radius smoothing normalise resample templates gamma
//                                      null_rejection  (normalise=auto, resample=-1: chosen
//                                      by cross-validation, dtw_model_selection.h)
//   hmm       discrete_hmm    DHMM     states symbols threshold delta downsample restarts seed
//                                      null_rejection                (alias: dhmm)
//   every row also: rejection=calibrated|thesis target_frr=0.02 (the self-calibrating
//   rejection, eval/frr_calibration.h; calibrated is the default)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/dynamic/dhmm_classifier.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/util/param_table.h"

namespace sign_hand::core {

enum class ClassifierKind { kPosture, kGesture };

// A key a classifier takes. Its type is the default's: bool is a flag (0/1/true/false), int
// an integer, double a number, string a word.
struct ClassifierKey {
  std::string name;
  ParamValue default_value;
  ParamCheck check;  // empty: any value of the type
  std::string doc;
};

// What a row makes or loads: a posture classifier or one of the gesture classifiers.
using AnyClassifier =
    std::variant<std::unique_ptr<PostureClassifier>, DtwClassifier, DhmmClassifier>;

struct ClassifierSpec {
  std::string name;                  // the CLI name
  std::vector<std::string> aliases;  // old spellings still accepted
  std::string model_type;            // [model] type of its model files
  std::string report_name;           // in tables and reports
  ClassifierKind kind = ClassifierKind::kPosture;
  std::vector<ClassifierKey> keys;
  std::vector<std::string> raw_sections;  // raw blocks of its model file
  // Throws std::invalid_argument naming the classifier and the key.
  std::function<AnyClassifier(const ClassifierParams&)> make;
  // Throws ModelFileError ("<file>:<line>: why").
  std::function<AnyClassifier(const ModelFileReader&, const ModelExpectation&)> load;

  bool dynamic() const { return kind == ClassifierKind::kGesture; }
  const ClassifierKey* key(const std::string& name) const;
  // The key's value in `params` (or its default), type- and range-checked; throws
  // std::invalid_argument "knn: parameter 'k' = 0: must be within [1, 128]".
  ParamValue value(const ClassifierParams& params, const std::string& key) const;
  double number(const ClassifierParams& params, const std::string& key) const;
  int integer(const ClassifierParams& params, const std::string& key) const;
  bool flag(const ClassifierParams& params, const std::string& key) const;
  std::string word(const ClassifierParams& params, const std::string& key) const;
  // Throws std::invalid_argument for a key the row does not take
  // ("knn: unknown parameter 'C' (known: k, null_coeff, ...)").
  void checkKeys(const ClassifierParams& params) const;
};

// The self-calibrating rejection (issue 10): with rejection=calibrated (the default) the
// training picks the row's calibration key (svm, knn, anbc: reject; dtw: gamma; hmm:
// threshold) from held-out predictions on the training data so that target_frr of the
// known held-out samples are rejected; rejection=thesis keeps the thesis' fixed value. A
// value given for the calibration key itself is used as it is (no calibration).
inline constexpr const char* kRejectionCalibrated = "calibrated";
inline constexpr const char* kRejectionThesis = "thesis";
inline constexpr double kDefaultTargetFrr = 0.02;
// "reject", "gamma" (dtw), "threshold" (hmm).
std::string rejectionCalibrationKey(const std::string& classifier);
struct RejectionPolicy {
  bool calibrated = true;
  double target_frr = kDefaultTargetFrr;
  std::string key;  // rejectionCalibrationKey
};
// Throws std::invalid_argument for an unknown classifier or a bad value.
RejectionPolicy rejectionPolicy(const std::string& classifier, const ClassifierParams& params);
// The fewest training rows a class needs (anbc: 2, a variance; the others: 1). A class with
// fewer is skipped by the training (skipSparseClasses, classify/posture_classifier.h).
std::size_t minRowsPerClass(const std::string& classifier);

// Every row, in the order above.
const std::vector<ClassifierSpec>& classifierRegistry();
// By CLI name or alias; throws std::invalid_argument "unknown classifier 'x' (known: ...)".
const ClassifierSpec& findClassifier(const std::string& name);
// By model type; nullptr for an unknown type.
const ClassifierSpec* findClassifierByModelType(const std::string& model_type);
// CLI names, all or of one kind.
std::vector<std::string> classifierNames();
std::vector<std::string> classifierNames(ClassifierKind kind);
// "svm, knn, anbc, dtw, hmm", for messages and --help.
std::string joinClassifierNames(const std::vector<std::string>& names);
// For --help: one line per key, "  k=10  neighbours voting" (name "" : every classifier).
std::string describeClassifierKeys(const std::string& name = "");
// "ND-DTW" for "dtw"; an unknown name is returned as it is.
std::string classifierReportName(const std::string& name);

// ---- the posture-classifier factory and loader, over the table

// "svm", "knn", "anbc".
std::vector<std::string> postureClassifierNames();
// Keys a posture classifier takes through makePostureClassifier (svm: no gamma).
std::vector<std::string> postureClassifierParamKeys(const std::string& name);
// Throws std::invalid_argument for an unknown or gesture classifier, an unknown key or a bad
// value.
std::unique_ptr<PostureClassifier> makePostureClassifier(const std::string& name,
                                                         const ClassifierParams& params = {});
// Reads any posture model file this package writes (parsed once), dispatching on its
// [model] type; checks it against `expect`. Throws ModelFileError ("<file>:<line>: why") for
// unreadable, corrupt, truncated, mismatched or gesture models.
std::unique_ptr<PostureClassifier> loadPostureClassifier(const std::string& path,
                                                         const ModelExpectation& expect = {});

}  // namespace sign_hand::core
