// Markdown for the evaluation report and the results page (docs/results.md): the project's
// tables beside the thesis' (thesis_results.h), in the layout of thesis Tables 4.5-4.16 and
// 5.2-5.4.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/eval/evaluation.h"
#include "sign_hand/eval/experiment.h"

namespace sign_hand::eval {

// Per class: each classifier's accuracy (%) and, where `experiment` names a thesis table
// ("hri_digits", ...; "" for none), the thesis' figure beside it; an average row (mean over
// classes, as the thesis' "Average") and an overall row (over samples).
std::string markdownAccuracyTable(const std::vector<TestResult>& results,
                                  const std::string& experiment);
// The same layout for the prediction time, microseconds per sample (the thesis' ms per 200
// or 20 samples converted).
std::string markdownTimeTable(const std::vector<TestResult>& results,
                              const std::string& experiment);
// Rows original class, columns predicted, fractions of the row with 3 decimals, blank for
// zero as the thesis prints them; a "rejected" column when anything was rejected.
std::string markdownConfusion(const ConfusionMatrix& matrix);
// "| a | b |" rows from cells; the first row is the header.
std::string markdownTable(const std::vector<std::vector<std::string>>& rows);

struct ReportSection {
  std::string heading;               // "HRI digits (thesis Tables 4.5-4.8)"
  std::string experiment;            // thesis experiment key, or ""
  std::vector<std::string> notes;    // paragraphs before the tables (data, protocol)
  std::vector<TestResult> results;   // one per classifier
  std::vector<std::string> figures;  // image paths relative to the report
  std::vector<std::pair<std::string, std::string>> blocks;  // (caption, preformatted text)
};

// The section: heading (##), notes, accuracy and time tables, each classifier's confusion
// matrix with the thesis' note on its confusions, figures, and the preformatted blocks
// (search and calibration tables).
std::string markdownSection(const ReportSection& section);

}  // namespace sign_hand::eval
