// Cross-validation splits (cross_validation.h): every fold partitions the rows, no subject
// is on both sides of a leave-subjects-out fold, every subject is tested exactly once, and
// stratified folds keep the class proportions and are reproducible from the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/dynamic/gesture_dataset.h"
#include "sign_hand/eval/cross_validation.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// train + test of a fold is exactly 0..n-1, each once, both sorted.
void expectPartition(const Fold& f, std::size_t n) {
  EXPECT_TRUE(std::is_sorted(f.train.begin(), f.train.end()));
  EXPECT_TRUE(std::is_sorted(f.test.begin(), f.test.end()));
  std::vector<std::size_t> all = f.train;
  all.insert(all.end(), f.test.begin(), f.test.end());
  std::sort(all.begin(), all.end());
  ASSERT_EQ(all.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(all[i], i);
}

std::vector<std::string> subjectsOfRows() {
  // 5 subjects, uneven row counts, interleaved as recordings of several people might be.
  std::vector<std::string> s;
  const char* names[] = {"s03", "s01", "s10", "s02", "s01", "s04"};
  for (int rep = 0; rep < 4; ++rep)
    for (int i = 0; i < 6; ++i)
      if (!(rep == 3 && i == 2)) s.push_back(names[i]);
  return s;
}

}  // namespace

TEST(CrossValidation, LeaveOneSubjectOutTestsEachSubjectOnce) {
  const std::vector<std::string> subjects = subjectsOfRows();
  const std::vector<Fold> folds = leaveSubjectsOutFolds(subjects);
  ASSERT_EQ(folds.size(), 5u);  // s01 s02 s03 s04 s10
  std::map<std::string, int> tested;
  for (const Fold& f : folds) {
    expectPartition(f, subjects.size());
    std::set<std::string> test, train;
    for (std::size_t i : f.test) test.insert(subjects[i]);
    for (std::size_t i : f.train) train.insert(subjects[i]);
    EXPECT_EQ(test.size(), 1u);
    for (const std::string& s : test) {
      EXPECT_EQ(train.count(s), 0u) << s << " is in both train and test";
      ++tested[s];
    }
  }
  EXPECT_EQ(tested.size(), 5u);
  for (const auto& [s, n] : tested) EXPECT_EQ(n, 1) << s;
  // Natural order: fold 0 tests s01 (rows 1, 4, 7, 10, ...).
  EXPECT_EQ(subjects[folds[0].test[0]], "s01");
  EXPECT_EQ(folds[0].test.size(), 8u);
}

TEST(CrossValidation, SubjectGroupsFormTheFolds) {
  const std::vector<std::string> subjects = subjectsOfRows();
  const std::vector<Fold> folds = leaveSubjectsOutFolds(subjects, 2);
  ASSERT_EQ(folds.size(), 2u);
  // Round-robin over s01 s02 s03 s04 s10: {s01, s03, s10} and {s02, s04}.
  std::vector<std::set<std::string>> groups(2);
  for (int g = 0; g < 2; ++g) {
    expectPartition(folds[g], subjects.size());
    for (std::size_t i : folds[g].test) groups[g].insert(subjects[i]);
    for (std::size_t i : folds[g].train) EXPECT_EQ(groups[g].count(subjects[i]), 0u);
  }
  EXPECT_EQ(groups[0], (std::set<std::string>{"s01", "s03", "s10"}));
  EXPECT_EQ(groups[1], (std::set<std::string>{"s02", "s04"}));
  EXPECT_THROW(leaveSubjectsOutFolds({"a", "a"}), std::invalid_argument);
  EXPECT_THROW(leaveSubjectsOutFolds({}), std::invalid_argument);
}

TEST(CrossValidation, StratifiedFoldsKeepClassProportions) {
  // 20 rows of class 0, 10 of class 1, 5 of class 2, interleaved; k = 5:
  // every test fold holds 4 + 2 + 1 rows.
  std::vector<int> labels;
  for (int i = 0; i < 35; ++i) labels.push_back(i < 20 ? 0 : i < 30 ? 1 : 2);
  std::rotate(labels.begin(), labels.begin() + 7, labels.end());
  const std::vector<Fold> folds = stratifiedKFolds(labels, 5, 42);
  ASSERT_EQ(folds.size(), 5u);
  std::vector<int> tested(labels.size(), 0);
  for (const Fold& f : folds) {
    expectPartition(f, labels.size());
    int per_class[3] = {0, 0, 0};
    for (std::size_t i : f.test) {
      ++per_class[labels[i]];
      ++tested[i];
    }
    EXPECT_EQ(per_class[0], 4);
    EXPECT_EQ(per_class[1], 2);
    EXPECT_EQ(per_class[2], 1);
  }
  for (int t : tested) EXPECT_EQ(t, 1);
  // Reproducible from the seed; another seed deals differently.
  const std::vector<Fold> again = stratifiedKFolds(labels, 5, 42);
  const std::vector<Fold> other = stratifiedKFolds(labels, 5, 43);
  bool differs = false;
  for (int g = 0; g < 5; ++g) {
    EXPECT_EQ(again[g].test, folds[g].test);
    differs = differs || other[g].test != folds[g].test;
  }
  EXPECT_TRUE(differs);
  EXPECT_THROW(stratifiedKFolds(labels, 1), std::invalid_argument);
  EXPECT_THROW(stratifiedKFolds(labels, 36), std::invalid_argument);
}

TEST(CrossValidation, UnevenClassesStayWithinOneRowOfTheirShare) {
  std::vector<int> labels(23, 0);
  for (int i = 0; i < 7; ++i) labels[i * 3] = 1;  // 7 of class 1, 16 of class 0
  const std::vector<Fold> folds = stratifiedKFolds(labels, 3, 1);
  std::size_t smallest = labels.size(), largest = 0;
  for (const Fold& f : folds) {
    int ones = 0;
    for (std::size_t i : f.test) ones += labels[i];
    EXPECT_GE(ones, 2);  // 7 / 3 = 2.33
    EXPECT_LE(ones, 3);
    smallest = std::min(smallest, f.test.size());
    largest = std::max(largest, f.test.size());
  }
  EXPECT_LE(largest - smallest, 1u);
}

TEST(CrossValidation, SubjectSplitAndSubsets) {
  PostureDataset d;
  d.feature_name = "f";
  d.feature_units = "m";
  d.dimension = 2;
  d.class_names = {"A", "B"};
  for (int i = 0; i < 6; ++i) {
    const double x[2] = {double(i), double(-i)};
    d.add(x, i % 2, i < 4 ? "s1" : "s2");
  }
  const Fold f = subjectSplit(d.subjects, {"s2"});
  EXPECT_EQ(f.train, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(f.test, (std::vector<std::size_t>{4, 5}));
  EXPECT_THROW(subjectSplit(d.subjects, {"s9"}), std::invalid_argument);
  const PostureDataset t = subsetPostureDataset(d, f.test);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.class_names, d.class_names);
  EXPECT_EQ(t.feature_name, "f");
  EXPECT_EQ(t.features, (std::vector<double>{4, -4, 5, -5}));
  EXPECT_EQ(t.labels, (std::vector<int>{0, 1}));
  EXPECT_EQ(t.subjects, (std::vector<std::string>{"s2", "s2"}));
  EXPECT_THROW(subsetPostureDataset(d, {6}), std::out_of_range);

  GestureDataset g;
  g.dimension = 1;
  g.class_names = {"yes", "no"};
  for (int i = 0; i < 3; ++i) {
    TimeSeries s(0, 1);
    const double v = i;
    s.append(&v);
    g.add(s, i % 2);
  }
  const GestureDataset h = subsetGestureDataset(g, {2, 0});
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h.samples[0].data, (std::vector<double>{2}));
  EXPECT_EQ(h.labels, (std::vector<int>{0, 0}));
  EXPECT_EQ(subsetOf(std::vector<std::string>{"a", "b", "c"}, {2, 0}),
            (std::vector<std::string>{"c", "a"}));
}
