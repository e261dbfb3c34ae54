#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sign_hand/eval/eval_model.h"
#include "sign_hand/eval/parameter_search.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// Two classes on a line, three subjects. Class "a": 3 tight samples per subject at x ~ 0;
// class "b": 40 samples per subject spread over 0.5 .. 4.4. Training on two subjects leaves
// 6 "a" rows, so k-NN with k > 12 outvotes every "a" query with "b" rows, while k <= 9 gets
// everything right.
EvalData problem(int subjects = 3) {
  PostureDataset d;
  d.feature_name = "line";
  d.dimension = 2;
  d.class_names = {"a", "b"};
  for (int s = 0; s < subjects; ++s) {
    const std::string who = "s0" + std::to_string(s);
    for (int j = 0; j < 3; ++j) {
      const double x[2] = {0.001 * j + 0.0003 * s, 0.0};
      d.add(x, 0, who);
    }
    for (int j = 0; j < 40; ++j) {
      const double x[2] = {0.5 + 0.1 * j + 0.001 * s, 0.0};
      d.add(x, 1, who);
    }
  }
  return EvalData::fromPostures(d);
}

}  // namespace

TEST(ParameterSearch, GridProductsExpandOnTopOfTheBase) {
  const ParamGrid grid = {parseGridProduct("kernel=linear;C=0.1,1"),
                          parseGridProduct("kernel=rbf;C=1,10;gamma=0.5,2")};
  const std::vector<ClassifierParams> points = expandGrid({{"seed", "3"}, {"C", "5"}}, grid);
  ASSERT_EQ(points.size(), 2u + 4u);
  EXPECT_EQ(points[0].str(), "C=0.1,kernel=linear,seed=3");
  EXPECT_EQ(points[1].str(), "C=1,kernel=linear,seed=3");
  EXPECT_EQ(points[2].str(), "C=1,gamma=0.5,kernel=rbf,seed=3");
  EXPECT_EQ(points[5].str(), "C=10,gamma=2,kernel=rbf,seed=3");
  EXPECT_THROW(parseGridProduct("k"), std::invalid_argument);
  EXPECT_THROW(parseGridProduct("=1,2"), std::invalid_argument);
  EXPECT_THROW(parseGridProduct(""), std::invalid_argument);
  // Every classifier has a default grid; the SVM's tries both kernels.
  for (const std::string& c : evalClassifierNames()) EXPECT_FALSE(defaultParamGrid(c).empty()) << c;
  EXPECT_EQ(defaultParamGrid("svm").size(), 2u);
}

TEST(ParameterSearch, PicksTheBestGridPointByLeaveSubjectsOut) {
  const EvalData data = problem();
  const ParamGrid grid = {parseGridProduct("k=20,9,1")};
  const SearchResult r = searchParameters("knn", {{"reject", "0"}}, grid, data, 5);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_NE(r.validation.find("leave-subjects-out, 3 folds"), std::string::npos) << r.validation;
  // k = 20: every "a" query outvoted (9 of 129 wrong); k = 9 and k = 1: all right.
  EXPECT_NEAR(r.rows[0].accuracy_percent, 100.0 * 120 / 129, 1e-9);
  EXPECT_DOUBLE_EQ(r.rows[1].accuracy_percent, 100.0);
  EXPECT_DOUBLE_EQ(r.rows[2].accuracy_percent, 100.0);
  EXPECT_EQ(r.rows[0].tested, 129u);  // every sample tested once
  // The best, ties to the earlier point.
  EXPECT_EQ(r.best, 1u);
  EXPECT_EQ(r.bestParams().text("k", ""), "9");
  const std::string table = formatSearchTable(r);
  EXPECT_NE(table.find("*           9"), std::string::npos) << table;
}

TEST(ParameterSearch, FailedPointsAreReportedAndKFoldOnlyWhenAsked) {
  const EvalData one_subject = problem(1);
  // One subject: no leave-subjects-out; refused unless k-fold is asked for.
  EXPECT_THROW(searchParameters("knn", {}, {parseGridProduct("k=1")}, one_subject, 3),
               std::invalid_argument);
  // k = 500 exceeds the training rows: that point fails, the others still count.
  const SearchResult r = searchParameters("knn", {{"reject", "0"}}, {parseGridProduct("k=500,1")},
                                          one_subject, 3, 1, 1, /*kfold=*/true);
  EXPECT_NE(r.validation.find("stratified 3-fold"), std::string::npos) << r.validation;
  EXPECT_FALSE(r.rows[0].error.empty());
  EXPECT_EQ(r.best, 1u);
  EXPECT_NE(formatSearchTable(r).find("failed"), std::string::npos);
  EXPECT_THROW(searchParameters("knn", {}, {parseGridProduct("k=500")}, one_subject, 3, 1, 1, true),
               std::invalid_argument);
}

TEST(ParameterSearch, TwoSubjectsAreTwoLeaveSubjectsOutFolds) {
  const EvalData two = problem(2);
  const SearchResult r =
      searchParameters("knn", {{"reject", "0"}}, {parseGridProduct("k=1,3")}, two, 5);
  EXPECT_NE(r.validation.find("leave-subjects-out, 2 folds of 2 training subjects"),
            std::string::npos)
      << r.validation;
  EXPECT_EQ(r.rows[0].tested, two.size());  // each sample tested once, by the other subject
  // Both k score 100 %: the tie goes to the simpler model, the larger k.
  EXPECT_DOUBLE_EQ(r.rows[0].label_accuracy_percent, r.rows[1].label_accuracy_percent);
  EXPECT_EQ(r.bestParams().text("k", ""), "3");
}

TEST(ParameterSearch, TiesPreferTheSimplerModel) {
  auto row = [](const std::string& params, double label_acc) {
    SearchRow r;
    r.params = ClassifierParams::parse(params);
    r.label_accuracy_percent = label_acc;
    r.accuracy_percent = label_acc;
    return r;
  };
  EXPECT_TRUE(betterSearchRow(row("kernel=linear,C=100", 90), row("kernel=rbf,C=1,gamma=0.1", 90)));
  EXPECT_FALSE(
      betterSearchRow(row("kernel=rbf,C=1,gamma=0.1", 90), row("kernel=linear,C=100", 90)));
  EXPECT_TRUE(betterSearchRow(row("kernel=rbf,C=1,gamma=0.1", 91), row("kernel=linear,C=1", 90)));
  EXPECT_TRUE(betterSearchRow(row("kernel=linear,C=0.1", 90), row("kernel=linear,C=10", 90)));
  EXPECT_TRUE(betterSearchRow(row("k=20", 80), row("k=1", 80)));
  EXPECT_TRUE(
      betterSearchRow(row("kernel=rbf,C=1,gamma=0.1", 80), row("kernel=rbf,C=1,gamma=1", 80)));
}
