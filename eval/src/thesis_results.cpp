#include "sign_hand/eval/thesis_results.h"

namespace sign_hand::eval {
namespace {

// One row of a thesis table: label, then (accuracy %, time ms) per classifier column.
struct Row {
  const char* label;
  double v[6];
};

// Builds one ThesisResult per classifier column of a table.
void addTable(std::vector<ThesisResult>* out, const std::string& table,
              const std::string& experiment, const std::vector<std::string>& classifiers,
              const std::vector<std::string>& confusion_tables,
              const std::vector<std::string>& notes, int samples_per_time,
              const std::vector<Row>& rows, const Row& average) {
  for (std::size_t c = 0; c < classifiers.size(); ++c) {
    ThesisResult r;
    r.table = table;
    r.experiment = experiment;
    r.classifier = classifiers[c];
    r.confusion_table = confusion_tables[c];
    r.confusion_note = notes[c];
    r.samples_per_time = samples_per_time;
    r.average_percent = average.v[2 * c];
    r.average_time_ms = average.v[2 * c + 1];
    for (const Row& row : rows) r.classes.push_back({row.label, row.v[2 * c], row.v[2 * c + 1]});
    out->push_back(std::move(r));
  }
}

std::vector<ThesisResult> build() {
  std::vector<ThesisResult> t;
  const std::vector<std::string> statics = {"svm", "knn", "anbc"};

  // Table 4.5 (HRI, 10 digits): SVM, KNN, ANBC; confusion matrices Tables 4.6-4.8.
  addTable(&t, "Table 4.5", "hri_digits", statics, {"Table 4.6", "Table 4.7", "Table 4.8"},
           {"1: 0.020; 6: 0.060 (as 2); 7: 0.095 (as 8)",
            "2: 0.015; 6: 0.020 (as 2); 7: 0.010 + 0.055 (the text's 6.5 % 7-8 confusion)",
            "1: 0.010; 2: 0.010; 6: 0.060 (as 2); 7: 0.040 + 0.085 (the text's 12.5 % 7-8 "
            "confusion); 8: 0.045; 9: 0.025"},
           200,
           {{"1", {98, 26.49, 100, 658.9, 99, 28.87}},
            {"2", {100, 31.21, 98.5, 493.6, 99, 24.34}},
            {"3", {100, 29.03, 100, 579.2, 100, 27.89}},
            {"4", {100, 28.08, 100, 581.3, 100, 26.80}},
            {"5", {100, 29.65, 100, 557.6, 100, 23.63}},
            {"6", {94, 21.39, 98, 538.9, 90, 25.96}},
            {"7", {90.5, 29.23, 93.5, 475.0, 87.5, 27.81}},
            {"8", {100, 23.50, 100, 451.0, 95.5, 25.27}},
            {"9", {100, 25.91, 100, 438.2, 97.5, 31.01}},
            {"0", {100, 31.65, 100, 440.8, 100, 23.06}}},
           {"average", {98.25, 27.614, 99.0, 521.45, 96.85, 26.464}});

  // Table 4.9 (HRI, 9 letters); confusion matrices Tables 4.10-4.12.
  addTable(&t, "Table 4.9", "hri_letters", statics, {"Table 4.10", "Table 4.11", "Table 4.12"},
           {"A: 0.040; C: 0.055 (as A); F: 0.030; X: 0.015",
            "A: 0.025; C: 0.040 (as A); F: 0.010; U: 0.010",
            "A: 0.040; B: 0.010; C: 0.115 (as A); F: 0.020 (as B); X: 0.050"},
           200,
           {{"A", {96, 30.92, 97.5, 489.6, 96, 24.36}},
            {"B", {100, 29.13, 100, 590.4, 99, 25.63}},
            {"C", {94.5, 33.64, 96, 462.3, 88.5, 23.84}},
            {"F", {97, 26.53, 99, 437.0, 98, 30.45}},
            {"I", {100, 24.39, 100, 635.9, 100, 27.11}},
            {"L", {100, 28.26, 100, 546.2, 100, 28.78}},
            {"U", {100, 30.87, 99, 501.7, 99, 25.12}},
            {"X", {98.5, 29.56, 100, 536.4, 95, 25.32}},
            {"Y", {100, 28.25, 100, 525.0, 100, 26.70}}},
           {"average", {98.44, 29.061, 99.06, 524.94, 97.27, 26.368}});

  // Table 4.13 (RRI, 10 digits); only ANBC's confusion matrix is printed (Table 4.14).
  addTable(
      &t, "Table 4.13", "rri_digits", statics, {"", "", "Table 4.14"},
      {"none printed (100 %)", "none printed (100 %)", "4: 0.020; 6: 0.030 (4 and 6 confused)"},
      200,
      {{"1", {100, 25.78, 100, 605.2, 100, 27.78}},
       {"2", {100, 30.11, 100, 481.8, 100, 23.44}},
       {"3", {100, 27.56, 100, 512.9, 100, 26.91}},
       {"4", {100, 26.18, 100, 518.7, 98, 23.49}},
       {"5", {100, 28.19, 100, 536.0, 100, 22.36}},
       {"6", {100, 23.30, 100, 483.5, 97, 24.06}},
       {"7", {100, 24.03, 100, 493.9, 100, 25.18}},
       {"8", {100, 27.05, 100, 449.7, 100, 22.72}},
       {"9", {100, 26.19, 100, 404.4, 100, 26.33}},
       {"0", {100, 31.56, 100, 413.6, 100, 24.50}}},
      {"average", {100, 26.995, 100, 489.97, 99.50, 24.677}});

  // Table 4.15 (RRI, 6 letters); only ANBC's confusion matrix is printed (Table 4.16).
  addTable(
      &t, "Table 4.15", "rri_letters", statics, {"", "", "Table 4.16"},
      {"none printed", "none printed (100 %)", "A: 0.015; C: 0.030 (A and C confused); X: 0.010"},
      200,
      {{"A", {100, 33.86, 100, 542.3, 98.5, 24.89}},
       {"C", {100, 30.48, 100, 515.8, 97, 22.71}},
       {"I", {100, 22.71, 100, 463.2, 100, 26.45}},
       {"L", {100, 29.16, 100, 539.0, 100, 25.53}},
       {"X", {99, 25.63, 100, 498.5, 99, 27.38}},
       {"Y", {100, 28.79, 100, 531.7, 100, 25.23}}},
      {"average", {99.83, 28.438, 100, 515.08, 99.08, 25.365}});

  // Table 5.2 (10 dynamic gestures): DHMM, ND-DTW; confusion matrices Tables 5.3, 5.4.
  addTable(&t, "Table 5.2", "gestures", {"hmm", "dtw"}, {"Table 5.3", "Table 5.4"},
           {"one: 0.050; good: 0.100 (as love); love: 0.100 (as good)",
            "one: 0.100 (as grab); good: 0.150 (as love); ok: 0.100 (as no); love: 0.100 (as "
            "good) and one sample rejected"},
           20,
           {{"grab", {100, 1937.9, 100, 114.72}},
            {"click", {100, 1269.8, 100, 101.12}},
            {"one", {95, 1584.3, 90, 200.60}},
            {"four", {100, 1298.7, 100, 161.28}},
            {"come", {100, 1825.8, 100, 137.66}},
            {"no", {100, 1695.5, 100, 325.80}},
            {"good", {90, 1735.9, 85, 261.31}},
            {"ok", {95, 1627.8, 90, 292.40}},
            {"L", {100, 1747.5, 100, 172.42}},
            {"love", {90, 1954.2, 85, 125.75}}},
           {"average", {97.00, 1667.74, 95.00, 189.301}});
  return t;
}

}  // namespace

const ThesisClassResult* ThesisResult::find(const std::string& label) const {
  for (const ThesisClassResult& c : classes)
    if (c.label == label) return &c;
  return nullptr;
}

const std::vector<ThesisResult>& thesisResults() {
  static const std::vector<ThesisResult> results = build();
  return results;
}

const ThesisResult* findThesisResult(const std::string& experiment, const std::string& classifier) {
  for (const ThesisResult& r : thesisResults())
    if (r.experiment == experiment && r.classifier == classifier) return &r;
  return nullptr;
}

}  // namespace sign_hand::eval
