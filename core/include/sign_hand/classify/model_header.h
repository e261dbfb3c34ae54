// The sections every classifier's model file opens with, written and checked in one place:
//
//   [model]    type <classifier type>
//   [feature]  name <feature>  dimension <N>  (units <unit>)
//   [classes]  count <K>  names <name> ...
//
// the two sections the feature-vector classifiers share,
//
//   [scaling]   lower -1  upper 1  min <N values>  max <N values>   (FeatureScaling)
//   [rejection] threshold <P in [0, 1]>  (then the classifier's own rejection keys)
//
// and the check of a loaded model against what its caller needs (ModelExpectation), so the
// SVM, the DTW and the HMM refuse a mismatched model with the same file:line messages.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/classify/feature_scaling.h"
#include "sign_hand/classify/model_file.h"

namespace sign_hand::core {

// What the caller of a loader requires of a model; empty / 0 fields are not checked. A
// mismatch throws ModelFileError naming the file, the line and both values.
struct ModelExpectation {
  std::string feature_name;              // e.g. "thesis_distances_9d"
  int feature_dimension = 0;             // e.g. 9
  std::vector<std::string> class_names;  // exact names in order
  int class_count = 0;                   // only the number of classes
};

struct ModelHeader {
  std::string type;
  std::string feature_name;
  int feature_dimension = 0;
  std::string feature_units;  // "" = not recorded (written only when set)
  std::vector<std::string> class_names;
};

struct ModelHeaderLimits {
  int max_dimension = 1 << 16;
  int max_classes = 32;
  bool units_required = false;
};

void writeModelHeader(ModelFileWriter& writer, const ModelHeader& header);

// Reads [model], [feature] and [classes], checks that the type is `expected_type`, the
// dimension and class count are within `limits`, the names match the count without repeats,
// and the model meets `expect`. Throws ModelFileError ("<file>:<line>: why").
ModelHeader readModelHeader(const ModelFileReader& file, const std::string& expected_type,
                            const ModelHeaderLimits& limits, const ModelExpectation& expect);

// [scaling]: the training min/max that map each feature to [-1, 1].
void writeScalingSection(ModelFileWriter& writer, const FeatureScaling& scaling);
// Checks the range is [-1, 1], `dimension` values each and min <= max per feature. Throws
// ModelFileError ("<file>:<line>: [scaling] why").
FeatureScaling readScalingSection(const ModelFileReader& file, int dimension);

// Begins [rejection] with its threshold; the caller may add its own keys after it.
void writeRejectionSection(ModelFileWriter& writer, double threshold);
// [rejection] threshold, checked to be within [0, 1]; ModelFileError otherwise.
double readRejectionThreshold(const ModelFileReader& file);

// How a model's rejection threshold was chosen (issue 10), written into [rejection] after the
// threshold as `method calibrated|fixed`, and for calibrated thresholds `target_frr F`
// (the false-reject rate aimed at, a fraction), `heldout_frr F` (what the held-out
// predictions gave) and `validation WORDS`. Files written before carry none of these keys
// and read as method "fixed".
struct RejectionCalibration {
  std::string method = "fixed";  // "calibrated" or "fixed"
  double target_frr = -1.0;      // < 0: not recorded
  double heldout_frr = -1.0;
  std::string validation;  // e.g. "leave-subjects-out 3 folds of 3 subjects"
  bool calibrated() const { return method == "calibrated"; }
};
// Adds the keys above to the section being written (call right after writeRejectionSection).
void writeRejectionCalibration(ModelFileWriter& writer, const RejectionCalibration& calibration);
// Reads them (absent: method "fixed"); ModelFileError for an unknown method or a rate
// outside [0, 1].
RejectionCalibration readRejectionCalibration(const ModelFileReader& file);

}  // namespace sign_hand::core
