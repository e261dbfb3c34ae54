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
// value accepts, e.g. ANBC's null rejection, count against the budget first), made more
// lenient where subjects were held out until no held-out subject's samples of one class lose
// more than group_frr (default 10 %, never below target_frr) to it. The pool alone is set by
// the signers most like each other: a new signer's less certain posture (the demo signer's L
// at p 0.81 against a pooled 0.9755) is rejected as a whole, because a live hold is rejected
// when most of its frames are. The pool's target met by every (subject, class) group instead
// lets the least certain two or three samples of the worst of a hundred or more groups set the
// threshold (0.14 for the 19 HRI classes): rejection all but off. A group may lose up to
// group_frr, which a hold survives (the debouncer reports a label holding 3/4 of its window).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/classify/model_header.h"
#include "sign_hand/eval/eval_data.h"

namespace sign_hand::eval {

// The bound per held-out (subject, class) group (fraction).
inline constexpr double kDefaultGroupFrr = 0.1;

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
                                    double target_frr, int folds = 5, unsigned seed = 1,
                                    double group_frr = kDefaultGroupFrr);

// The rule above on accept_at values in groups: the pool's value at target_frr, made more
// lenient for every group that would lose more than group_frr of its samples to it. Exposed
// for tests; group_frr = target_frr is "the target met by every group", 1 the pool alone.
double chooseEveryGroupValue(const std::vector<std::vector<double>>& groups,
                             bool higher_rejects_more, double target_frr, double group_frr,
                             double max_value = 1.0);

// Picks the value from pooled accept_at values (NaN: no value accepts the sample). Exposed
// for tests. `higher_rejects_more`: confidence thresholds (accepted at values <= accept_at);
// else dtw's gamma (accepted at values >= accept_at). `max_value` caps confidence
// thresholds (1).
double chooseTargetFrrValue(std::vector<double> accept_at, bool higher_rejects_more,
                            double target_frr, double max_value = 1.0);

}  // namespace sign_hand::eval
