// Enrolling a new signer (issue 10 item 7, "a new signer in a minute"): a few seconds of each
// posture from a person the shipped model has never seen adapt that model to them.
//
// Adaptation: the model is retrained on its own training rows plus the signer's rows, the
// signer's rows weighted. Debian's libsvm (3.24) has no per-sample weights (svm_problem is
// l, y, x; its weight_label/weight are per class, which cannot tell the signer's rows of a
// class from everyone else's), so the weight is given by replication: each of the signer's
// rows is added `replication` times. For a C-SVC that is exactly a per-sample cost of
// replication * C (r copies of a row put r times its hinge loss in the primal), for ANBC a
// per-row weight of the Gaussians' mean and variance, for k-NN r votes. The factor is chosen
// so that the signer's copies number `signer_share` of the base rows (0.2: as two subjects of
// the shipped models' ten weigh), at least 1 and at most max_replication; a share rather
// than a count of subjects, because k-NN and ANBC files do not record who signed their rows.
// For ANBC this is the
// refit of its adaptive mode (AnbcClassifier::adapt: training rows plus labelled rows of the
// new signer, each row the same weight), made permanent: the signer's rows are training rows
// of the saved model, so a later adaptive buffer starts from them.
//
// Base rows: k-NN and ANBC model files carry their training rows; an SVM file keeps only its
// support vectors, so its training set is read again (the caller passes it).
//
// Rejection: the threshold is recalibrated for the signer the way the training calibrates it
// (eval/frr_calibration.h), with the signer's own rows held out: their rows are split into
// `calibration_folds` contiguous stretches per class (later frames are never trained on when
// earlier ones are tested, as far as the recording's order goes), the model is adapted
// without each stretch with the knob at its accepting end, and the threshold is the strictest
// that rejects at most the target false-reject rate of the held-out signer rows, but never
// stricter than the base's: the base threshold meets the target on whole subjects it never
// saw, while stretches of one recording look more alike than the signer's next recording
// will, so they may relax the threshold (a signer the base is unsure of, as real people were
// in issue 10) but not tighten it. With fewer
// than min_calibration_rows signer rows, the base model's threshold is kept (too few to
// estimate a 2 % quantile).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "sign_hand/classify/classifier_params.h"
#include "sign_hand/classify/model_header.h"
#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/data/posture_dataset.h"

namespace sign_hand::eval {

struct EnrolmentOptions {
  // The signer's copies number this fraction of the base rows (bench_enrol compares 0.1, 0.2
  // and 0.5 on held-out simulated signers).
  double signer_share = 0.2;
  int max_replication = 50;
  int calibration_folds = 3;
  std::size_t min_calibration_rows = 30;
  double target_frr = -1.0;  // < 0: the base model's calibrated target, else 0.02
  bool recalibrate = true;   // false: keep the base model's threshold
};

struct EnrolmentResult {
  std::unique_ptr<core::PostureClassifier> model;  // adapted, trained, threshold set
  std::string classifier;                          // "svm", "knn", "anbc"
  core::ClassifierParams params;                   // what it was trained with
  std::size_t base_rows = 0, signer_rows = 0;
  int replication = 1;
  std::vector<std::string> signer_classes_missing;  // base classes the signer did not sign
  double base_threshold = 0.0, threshold = 0.0;
  // Held-out signer rows the threshold was chosen on (0: kept the base threshold), and the
  // fraction of them each threshold rejects.
  std::size_t calibration_rows = 0;
  double heldout_frr = 0.0, base_threshold_heldout_frr = 0.0;
  std::vector<std::string> notes;  // one line each: weighting, calibration, what was skipped
};

// The CLI name of a posture model ("svm" for svm_linear_ovo, "knn", "anbc") and the registry
// parameters that make the same classifier again (C and seed; k, scaling, null rejection;
// gamma, null rejection, scaling, buffer, adapt_every; reject). Throws std::invalid_argument
// for a model type it does not know.
std::string postureModelClassifier(const core::PostureClassifier& model);
core::ClassifierParams postureModelParams(const core::PostureClassifier& model);

// The training rows a model file carries (knn, anbc), with subject "base"; false for an SVM.
bool modelTrainingRows(const core::PostureClassifier& model, core::PostureDataset* out);

// Adapts `base` to the signer. `base_data`: the base model's training rows with their
// subjects (modelTrainingRows, or the SVM's training set), in the base model's classes;
// `signer`: the signer's rows in the same classes (buildPostureDataset with
// base.classNames()), missing classes allowed. Throws std::invalid_argument naming the
// problem: untrained base, classes or feature that do not match, no signer rows.
EnrolmentResult enrolSigner(const core::PostureClassifier& base,
                            const core::PostureDataset& base_data,
                            const core::PostureDataset& signer, const std::string& signer_name,
                            const EnrolmentOptions& options = {});

// "config/models/hri_letters.model" + "p01" -> "config/models/hri_letters.p01.model": beside
// the base, never the base itself. Throws std::invalid_argument for a name that is empty,
// "model", or holds anything but letters, digits, '_' and '-'.
std::string enrolledModelPath(const std::string& base_path, const std::string& name);

}  // namespace sign_hand::eval
