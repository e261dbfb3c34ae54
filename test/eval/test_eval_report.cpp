#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sign_hand/eval/markdown_report.h"
#include "sign_hand/eval/thesis_results.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

TestResult result(const std::string& classifier, const ConfusionMatrix& m, std::vector<double> us) {
  TestResult r;
  r.classifier = classifier;
  r.description = classifier + " (test)";
  r.matrix = m;
  r.class_us = us;
  r.class_timed.clear();
  for (std::size_t c = 0; c < m.classNames().size(); ++c)
    r.class_timed.push_back(m.rowTotal(static_cast<int>(c)));
  return r;
}

}  // namespace

// The transcription of the thesis' tables is checked against the tables' own "Average"
// rows: each is the mean of its column (accuracies to the printed 2 decimals, times to 0.01).
TEST(ThesisResults, AveragesAgreeWithTheTranscribedRows) {
  ASSERT_EQ(thesisResults().size(), 14u);  // 4 static tables x 3 + Table 5.2 x 2
  for (const ThesisResult& t : thesisResults()) {
    double acc = 0, ms = 0;
    for (const ThesisClassResult& c : t.classes) {
      acc += c.accuracy_percent;
      ms += c.time_ms;
    }
    acc /= t.classes.size();
    ms /= t.classes.size();
    EXPECT_NEAR(acc, t.average_percent, 0.01) << t.table << " " << t.classifier;
    EXPECT_NEAR(ms, t.average_time_ms, 0.011) << t.table << " " << t.classifier;
  }
  const ThesisResult* svm = findThesisResult("hri_digits", "svm");
  ASSERT_NE(svm, nullptr);
  EXPECT_EQ(svm->table, "Table 4.5");
  EXPECT_EQ(svm->average_percent, 98.25);
  EXPECT_NEAR(svm->averageUsPerSample(), 27.614 * 1000 / 200, 1e-9);
  EXPECT_EQ(svm->find("7")->accuracy_percent, 90.5);
  const ThesisResult* dtw = findThesisResult("gestures", "dtw");
  ASSERT_NE(dtw, nullptr);
  EXPECT_EQ(dtw->confusion_table, "Table 5.4");
  EXPECT_NEAR(dtw->averageUsPerSample(), 189.301 * 1000 / 20, 1e-9);  // per 20 gestures
  EXPECT_EQ(findThesisResult("rri_letters", "knn")->classes.size(), 6u);
  EXPECT_EQ(findThesisResult("hri_letters", "anbc")->find("C")->accuracy_percent, 88.5);
  EXPECT_EQ(findThesisResult("gestures", "svm"), nullptr);
}

TEST(MarkdownReport, ConfusionMatrixAsTheThesisPrintsIt) {
  ConfusionMatrix m({"A", "B"});
  m.add(0, 0, false);
  m.add(0, 0, false);
  m.add(0, 0, false);
  m.add(0, 1, false);
  m.add(1, 1, false);
  m.add(1, 1, true);
  EXPECT_EQ(markdownConfusion(m),
            "| orig \\ pred | A | B | rejected |\n"
            "|---|--:|--:|--:|\n"
            "| **A** | 0.750 | 0.250 |  |\n"
            "| **B** |  | 0.500 | 0.500 |\n");
}

TEST(MarkdownReport, AccuracyAndTimeBesideTheThesis) {
  // Two HRI digit classes only: the thesis' rows for 1 and 6 appear beside ours.
  ConfusionMatrix m({"1", "6"});
  for (int i = 0; i < 4; ++i) m.add(0, 0, false);
  for (int i = 0; i < 3; ++i) m.add(1, 1, false);
  m.add(1, 0, false);
  const TestResult r = result("svm", m, {1.5, 2.5});
  const std::string acc = markdownAccuracyTable({r}, "hri_digits");
  EXPECT_EQ(acc,
            "| class | samples | SVM % | thesis Table 4.5 |\n"
            "|---|--:|--:|--:|\n"
            "| 1 | 4 | 100.00 | 98.00 |\n"
            "| 6 | 4 | 75.00 | 94.00 |\n"
            "| **average** | 8 | **87.50** | **98.25** |\n"
            "| overall |  | 87.50 |  |\n");
  const std::string time = markdownTimeTable({r}, "hri_digits");
  EXPECT_NE(time.find("| 1 | 4 | 1.50 | 132.4 |"), std::string::npos) << time;  // 26.49 ms / 200
  EXPECT_NE(time.find("| **average** | 8 | **2.00** | **138.07** |"), std::string::npos) << time;
  // Without a thesis experiment: no thesis columns.
  EXPECT_EQ(markdownAccuracyTable({r}, "").find("thesis"), std::string::npos);
}

TEST(MarkdownReport, SectionHasTablesConfusionFiguresAndBlocks) {
  ConfusionMatrix m({"grab", "no"});
  m.add(0, 0, false);
  m.add(1, 0, false);
  ReportSection s;
  s.heading = "gestures";
  s.experiment = "gestures";
  s.notes = {"Some data."};
  s.results = {result("dtw", m, {10, 20})};
  s.figures = {"figures/g.png"};
  s.blocks = {{"Search:", "table\n"}};
  const std::string md = markdownSection(s);
  EXPECT_EQ(md.rfind("## gestures\n\nSome data.\n\n", 0), 0u);
  EXPECT_NE(md.find("| grab | 1 | 100.00 | 100.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| no | 1 | 0.00 | 100.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("(cf. thesis Table 5.4)"), std::string::npos);
  EXPECT_NE(md.find("![g.png](figures/g.png)"), std::string::npos);
  EXPECT_NE(md.find("Search:\n\n```\ntable\n```"), std::string::npos);
}
