// Calibrating a classifier's rejection threshold on held-out data (issue 4), with the
// open-set rates the thesis could not report (its rejection thresholds, 0.8 for the SVM and
// the GRT defaults elsewhere, were set by hand):
//   false-accept rate (FAR)   unknown samples (postures / gestures of classes the model was
//                             not trained on) that were accepted as some known class
//   false-reject rate (FRR)   known samples that were rejected
//   error                     known samples accepted as the wrong class
//   accuracy                  known samples accepted as the right class (100 - FRR - error)
// all in percent. The sweep sets each value of the model's rejection knob (eval_model.h) on
// the trained model and re-predicts both sets.
//
// Operating point: with max_far < 0, the value minimising FAR + (100 - accuracy), i.e. the
// balanced error of "unknowns rejected" and "knowns recognised"; with max_far >= 0, the most
// accurate value whose FAR is at most max_far (falling back to the balanced rule if none
// is). Ties go to the value that rejects less.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/eval_model.h"

namespace sign_hand::eval {

struct OpenSetRates {
  std::size_t known = 0, unknown = 0;
  std::size_t known_rejected = 0, known_wrong = 0, unknown_accepted = 0;
  double farPercent() const { return unknown ? 100.0 * unknown_accepted / unknown : 0.0; }
  double frrPercent() const { return known ? 100.0 * known_rejected / known : 0.0; }
  double errorPercent() const { return known ? 100.0 * known_wrong / known : 0.0; }
  double accuracyPercent() const { return 100.0 - frrPercent() - errorPercent(); }
};

// Rates from outcomes: `known_labels` the true labels (model class order) of the known
// samples' outcomes; `unknown` the outcomes of unknown samples.
OpenSetRates openSetRates(const std::vector<EvalOutcome>& known,
                          const std::vector<int>& known_labels,
                          const std::vector<EvalOutcome>& unknown);
// The model's rates at its current setting. `known` has the model's classes; `unknown` any.
OpenSetRates measureOpenSet(EvalModel& model, const EvalData& known, const EvalData& unknown);

struct CalibrationRow {
  double value = 0.0;
  OpenSetRates rates;
};

struct CalibrationResult {
  RejectionKnob knob;
  std::vector<CalibrationRow> rows;  // in grid order
  std::size_t chosen = 0;
  double max_far = -1.0;
  double chosenValue() const { return rows.at(chosen).value; }
};

// Picks the operating point among rows (see above). Rows must not be empty.
std::size_t chooseOperatingPoint(const std::vector<CalibrationRow>& rows, bool higher_rejects_more,
                                 double max_far);

// Sweeps `grid` (the knob's default grid if empty) on a trained model, leaves the model at
// the chosen value. Throws std::invalid_argument if either set is empty.
CalibrationResult calibrateRejection(EvalModel& model, const EvalData& known,
                                     const EvalData& unknown, std::vector<double> grid = {},
                                     double max_far = -1.0);

// Plain-text table: value, FAR, FRR, error, accuracy; the chosen row marked '*'.
std::string formatCalibrationTable(const CalibrationResult& result);

}  // namespace sign_hand::eval
