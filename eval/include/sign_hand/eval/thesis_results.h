// The thesis' published results (chapters 4.6 and 5.6), transcribed from its tables, so
// that the evaluation prints and the results page shows the project's figures beside them.
//
// Experiments: "hri_digits" (Table 4.5), "hri_letters" (Table 4.9), "rri_digits"
// (Table 4.13), "rri_letters" (Table 4.15), "gestures" (Table 5.2); classifiers "svm",
// "knn", "anbc" and "dtw", "hmm" (the thesis' ND-DTW and DHMM). Class names are the
// project's labels (the thesis' "One" is "1", "Zero" is "0").
//
// Times: the thesis gives, per class, the time to predict that class' test samples as a
// batch: 200 samples for the postures ("the running time of predicting every 200 test
// samples", 4.6.1) and 20 for the gestures (5.6.1), in ms; timePerSampleUs() converts.
// Accuracies are the thesis' per-class percentages; `average_percent` its "Average" row
// (the mean over classes, as printed).
//
// Confusion matrices: the text of the thesis keeps each row's values but not their columns,
// so `confusion_note` lists each row's off-diagonal values, with the predicted class where
// the thesis' discussion names it ("6: 0.060 (as 2)"); the diagonal is the accuracy above.
#pragma once

#include <string>
#include <vector>

namespace sign_hand::eval {

struct ThesisClassResult {
  std::string label;
  double accuracy_percent;
  double time_ms;  // for `samples_per_time` predictions
};

struct ThesisResult {
  std::string table;            // "Table 4.5"
  std::string experiment;       // "hri_digits"
  std::string classifier;       // "svm"
  std::string confusion_table;  // "Table 4.6", or "" where the thesis printed none
  std::string confusion_note;   // what the thesis says of the confusions
  int samples_per_time = 200;
  double average_percent = 0;
  double average_time_ms = 0;
  std::vector<ThesisClassResult> classes;

  double timePerSampleUs(double time_ms) const { return time_ms * 1000.0 / samples_per_time; }
  double averageUsPerSample() const { return timePerSampleUs(average_time_ms); }
  // nullptr if the thesis has no such class.
  const ThesisClassResult* find(const std::string& label) const;
};

const std::vector<ThesisResult>& thesisResults();
// nullptr if the thesis has no such result.
const ThesisResult* findThesisResult(const std::string& experiment, const std::string& classifier);

}  // namespace sign_hand::eval
