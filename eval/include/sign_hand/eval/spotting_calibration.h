// The gesture model's rejection calibrated where it is used: on the live spotter's windows over
// whole signing sessions (issue 11), not on isolated clips. Per class, a rejection coefficient
// gamma_c (threshold mu_c + gamma_c sigma_c, dtw_classifier.h) from sessions of held-out
// training subjects (issue 10 item 1: whole subjects held out, as eval/frr_calibration.h).
//
// What a window says, in gamma units of the model that matched it: z = (d - mu_c) / sigma_c,
// the gamma at which a window whose nearest template is of class c, at distance d, would just
// be accepted. Over one session, per class c (core::GestureSpotter's windows, every one the
// DTW saw, accepted or not, so the evidence does not depend on any threshold):
//  * own:     per gesture of class c, the lowest z of the windows over it (by at least half of
//             the shorter of the two, as eval/gesture_spotting_score.h matches a report) that c
//             wins: it is found at gamma_c >= z. +inf when c wins no window over it.
//  * foreign: per false event, the lowest z of a run of overlapping windows that c wins and that
//             touch no gesture of class c (idle hands, fidgeting, postures and the moves between
//             them, other gestures): a false alarm (or a wrong label) at gamma_c >= z.
//
// The choice, per class: the gamma that minimises missed plus false (each counts the same:
// precision and recall have the same target), the lowest of the minimising values (with no
// conflict, the largest own value), padded towards the next foreign value by pad_share of the
// gap between the class's own values' 10th and 90th percentiles (new signers spread a little
// further than the held-out training signers), never past the midpoint to that next foreign
// value, and never below `min_gamma`. pad_share 0 / 0.25 / 0.5 on simulated signers s20-s29 and
// s50-s59: recall 98.7 / 99.3 / 99.3 %, precision 99.3-99.7 / 99.0 / 98.7-99.0 %, latency p99
// 450-525 / 525-633 / 633-650 ms; on s10-s49 (three groups of 300 gestures) 0.25 kept more
// recall (98.3 / 98.0 / 97.3 % against 97.3 / 96.3 / 97.3 %) at the same precision.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sign_hand/classify/model_header.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/eval/gesture_spotting_score.h"
#include "sign_hand/frame.h"
#include "sign_hand/pipeline/gesture_spotter.h"

namespace sign_hand::eval {

// One signing session: its frames in order and its gesture spans (ground truth).
struct SpottingSession {
  std::string subject;
  std::vector<core::HandFrame> frames;
  std::vector<FrameSpan> gestures;
};

struct SpottingEvidence {
  std::vector<std::vector<double>> own;      // per class, per gesture of it: z (see above)
  std::vector<std::vector<double>> foreign;  // per class, per false event: z
  void add(const SpottingEvidence& other);   // appends, class by class
};

// Runs `session` through a GestureSpotter of `model` with `options` and collects the above.
SpottingEvidence collectSpottingEvidence(std::shared_ptr<const core::DtwClassifier> model,
                                         const core::GestureSpotterOptions& options,
                                         const SpottingSession& session);

struct SpottingGammaOptions {
  int folds = 5;            // leave-subjects-out folds of the training subjects
  double pad_share = 0.25;  // of the own values' 10-90th percentile gap (see above)
  double min_gamma = 0.0;   // never stricter than this
};

// The value for one class (exposed for tests): own and foreign as above.
double chooseSpottingGamma(std::vector<double> own, std::vector<double> foreign,
                           const SpottingGammaOptions& options = {});

struct SpottingGammaCalibration {
  std::vector<std::string> class_names;
  std::vector<double> gamma;        // per class
  std::vector<int> own, foreign;    // per class: gestures and false events seen
  std::vector<int> missed, falses;  // per class: of those, missed / accepted at gamma
  std::string validation;           // "leave-subjects-out 5 folds of 10 subjects, 10 sessions"
  SpottingEvidence evidence;        // pooled over the held-out sessions
  // For the model file (model_header.h): method calibrated, heldout_frr = missed / own.
  core::RejectionCalibration record() const;
  // A few lines for logs: per class its gamma, counts and the own / foreign ranges.
  std::string summary() const;
};

// Trains a DtwClassifier with `dtw` (its choose_* already resolved: the final model's
// normalisation and resampling) fold by fold on `train` without the fold's subjects, runs each
// held-out subject's session(s) (`sessions(subject)`) through the spotter with `spotter`, and
// chooses every class's gamma from the pooled evidence. Throws std::invalid_argument with
// fewer than two training subjects, or when a fold cannot be trained.
SpottingGammaCalibration calibrateSpottingGamma(
    const core::DtwOptions& dtw, const core::GestureDataset& train,
    const std::vector<std::string>& subjects, const core::GestureSpotterOptions& spotter,
    const std::function<std::vector<SpottingSession>(const std::string& subject)>& sessions,
    const SpottingGammaOptions& options = {});

}  // namespace sign_hand::eval
