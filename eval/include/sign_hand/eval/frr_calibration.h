// The self-calibrating rejection (issue 10): a classifier's rejection threshold picked at
// training time from held-out predictions on its own training data, so that a stated
// fraction of known samples of people the model has not seen is rejected (the false-reject
// rate, FRR), instead of the thesis' fixed thresholds (SVM p >= 0.8, DTW gamma 0.25, ...),
// which were tuned on the thesis' own signers and reject most of a new person's frames.
//
// Held-out predictions: whole subjects are held out where the data carry two or more
// subjects (leave-subjects-out, up to `folds` subject groups: two subjects give two folds),
// else stratified k-fold over the samples. Each fold's model is trained with its rejection
// knob at the accepting end; every held-out sample then gives the knob value at which it
// would just be accepted (EvalOutcome::accept_at: the confidence for svm / knn / anbc /
// hmm, (distance - mu) / sigma of the predicted class for dtw). The chosen value is the
// strictest one that rejects at most target_frr of the pooled held-out samples (samples no
// value accepts, e.g. ANBC's null rejection, count against the budget first) and, where
// subjects were held out, at most target_frr of each held-out subject's own samples of each
// class (the most lenient of those groups' values: a new signer is one more person, and a
// live hold of a posture is rejected when most of its frames are).
#pragma once

#include <cstddef>
#include <string>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/classify/model_header.h"
#include "sign_hand/eval/eval_data.h"

namespace sign_hand::eval {

struct FrrCalibration {
  std::string key;     // the parameter set: reject (svm knn anbc), gamma (dtw), threshold (hmm)
  double value = 0.0;  // the chosen value
  double target_frr = 0.0;        // fraction
  double heldout_frr = 0.0;       // fraction of the held-out known samples rejected at `value`
  double heldout_accuracy = 0.0;  // fraction accepted and right at `value`
  std::size_t samples = 0;        // held-out predictions pooled
  std::string validation;         // "leave-subjects-out 2 folds of 2 subjects", ...
  // For the model file (model_header.h).
  core::RejectionCalibration record() const;
  // One line for logs.
  std::string summary() const;
};

// Trains `classifier` with `params` fold by fold on `train` and picks the value. Folds whose
// training part cannot be trained (a class signed only by the held-out subject) are skipped.
// Throws std::invalid_argument when no fold could be used.
FrrCalibration calibrateToTargetFrr(const std::string& classifier,
                                    const core::ClassifierParams& params, const EvalData& train,
                                    double target_frr, int folds = 5, unsigned seed = 1);

// Picks the value from pooled accept_at values (NaN: no value accepts the sample). Exposed
// for tests. `higher_rejects_more`: confidence thresholds (accepted at values <= accept_at);
// else dtw's gamma (accepted at values >= accept_at). `max_value` caps confidence
// thresholds (1).
double chooseTargetFrrValue(std::vector<double> accept_at, bool higher_rejects_more,
                            double target_frr, double max_value = 1.0);

}  // namespace sign_hand::eval
