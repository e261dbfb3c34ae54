#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "sign_hand/eval/experiment.h"
#include "sign_hand/eval/rejection_calibration.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// A model whose answer is written in the sample: feature 0 is the confidence, feature 1 the
// predicted class; it rejects below its threshold (higher rejects more, like the SVM's).
class ScriptedModel : public EvalModel {
 public:
  explicit ScriptedModel(std::vector<std::string> names) : names_(std::move(names)) {
    classifier_ = "scripted";
  }
  void train(const EvalData&) override {}
  EvalOutcome predict(const EvalData& d, std::size_t i) override {
    const double* x = d.postures.row(i);
    return {static_cast<int>(x[1]), x[0], x[0] < threshold_};
  }
  std::vector<std::string> classNames() const override { return names_; }
  RejectionKnob rejectionKnob() const override {
    return {"reject", "scripted threshold", true, {0.0, 0.5, 0.7, 0.9}};
  }
  void setRejection(double v) override { threshold_ = v; }
  std::string describe() const override { return "scripted"; }

 private:
  std::vector<std::string> names_;
  double threshold_ = 0.0;
};

// rows: (confidence, predicted class, true class).
EvalData data(const std::vector<std::string>& names,
              const std::vector<std::array<double, 3>>& rows) {
  PostureDataset d;
  d.feature_name = "scripted";
  d.dimension = 2;
  d.class_names = names;
  for (const auto& r : rows) {
    const double x[2] = {r[0], r[1]};
    d.add(x, static_cast<int>(r[2]), "s00");
  }
  return EvalData::fromPostures(d);
}

}  // namespace

// Hand-worked: 4 known samples (confidences 0.95 right, 0.8 right, 0.6 wrong, 0.4 right) and
// 3 unknown samples (confidences 0.85, 0.65, 0.3).
//   threshold 0.0: all accepted.    FAR 3/3 = 100 %, FRR 0 %,    error 25 %, acc 75 %
//   threshold 0.5: known 0.4 out;   FAR 2/3 = 66.67, FRR 25 %,   error 25 %, acc 50 %
//   threshold 0.7: known 0.6, 0.4;  FAR 1/3 = 33.33, FRR 50 %,   error 0 %,  acc 50 %
//   threshold 0.9: only 0.95 known; FAR 0 %,         FRR 75 %,   error 0 %,  acc 25 %
// Balanced error FAR + (100 - acc): 125, 116.67, 83.33, 75 -> 0.9 is chosen.
// With FAR <= 40 %: 0.7 (acc 50) and 0.9 (acc 25) qualify -> 0.7.
TEST(RejectionCalibration, HandWorkedFarFrrAndOperatingPoint) {
  const std::vector<std::string> names = {"a", "b"};
  const EvalData known = data(names, {{0.95, 0, 0}, {0.8, 1, 1}, {0.6, 0, 1}, {0.4, 1, 1}});
  const EvalData unknown = data(names, {{0.85, 0, 0}, {0.65, 1, 0}, {0.3, 0, 0}});
  ScriptedModel model(names);
  const CalibrationResult r = calibrateRejection(model, known, unknown);
  ASSERT_EQ(r.rows.size(), 4u);
  const double far[] = {100.0, 200.0 / 3, 100.0 / 3, 0.0};
  const double frr[] = {0, 25, 50, 75}, err[] = {25, 25, 0, 0}, acc[] = {75, 50, 50, 25};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(r.rows[i].rates.farPercent(), far[i], 1e-9) << i;
    EXPECT_NEAR(r.rows[i].rates.frrPercent(), frr[i], 1e-9) << i;
    EXPECT_NEAR(r.rows[i].rates.errorPercent(), err[i], 1e-9) << i;
    EXPECT_NEAR(r.rows[i].rates.accuracyPercent(), acc[i], 1e-9) << i;
  }
  EXPECT_EQ(r.chosenValue(), 0.9);
  // The model is left at the chosen value.
  EXPECT_TRUE(model.predict(known, 1).rejected);

  const CalibrationResult capped = calibrateRejection(model, known, unknown, {}, 40.0);
  EXPECT_EQ(capped.chosenValue(), 0.7);
  // A cap nothing meets falls back to the balanced rule.
  EXPECT_EQ(calibrateRejection(model, known, unknown, {0.0, 0.5}, 10.0).chosenValue(), 0.5);

  const std::string table = formatCalibrationTable(capped);
  EXPECT_NE(table.find("*         0.7"), std::string::npos) << table;
  EXPECT_NE(table.find("33.33"), std::string::npos) << table;
}

TEST(RejectionCalibration, TiesGoToTheValueThatRejectsLess) {
  std::vector<CalibrationRow> rows(3);
  rows[0].value = 1.0;
  rows[1].value = 2.0;
  rows[2].value = 3.0;
  for (auto& r : rows) {
    r.rates.known = 10;
    r.rates.unknown = 10;
  }
  // Equal rates everywhere: higher rejects more -> the smallest value; else the largest.
  EXPECT_EQ(chooseOperatingPoint(rows, true, -1.0), 0u);
  EXPECT_EQ(chooseOperatingPoint(rows, false, -1.0), 2u);
  EXPECT_THROW(chooseOperatingPoint({}, true, -1.0), std::invalid_argument);
  ScriptedModel model({"a", "b"});
  const EvalData some = data({"a", "b"}, {{0.9, 0, 0}});
  const EvalData none = data({"a", "b"}, {});
  EXPECT_THROW(calibrateRejection(model, some, none), std::invalid_argument);
}

TEST(EvalExperiment, TestModelCountsRejectionsAndTimesEachClass) {
  const std::vector<std::string> names = {"a", "b"};
  const EvalData test = data(names, {{0.95, 0, 0}, {0.2, 0, 0}, {0.9, 0, 1}, {0.9, 1, 1}});
  ScriptedModel model(names);
  model.setRejection(0.5);
  const TestResult r = testModel(model, test, 2);
  EXPECT_EQ(r.matrix.total(), 4u);
  EXPECT_EQ(r.matrix.rejected(), 1u);
  EXPECT_EQ(r.matrix.count(0, 0), 1u);
  EXPECT_EQ(r.matrix.count(1, 0), 1u);
  EXPECT_EQ(r.matrix.count(1, 1), 1u);
  EXPECT_DOUBLE_EQ(r.matrix.accuracyPercent(), 50.0);
  EXPECT_EQ(r.class_timed, (std::vector<std::size_t>{2, 2}));
  EXPECT_GE(r.usPerSample(), 0.0);
  ASSERT_EQ(r.outcomes.size(), 4u);
  EXPECT_TRUE(r.outcomes[1].rejected);

  // Pooling two folds adds the counts.
  TestResult pooled = r;
  pooled.pool(r);
  EXPECT_EQ(pooled.matrix.total(), 8u);
  EXPECT_EQ(pooled.matrix.rejected(), 2u);
  EXPECT_EQ(pooled.outcomes.size(), 8u);
  // A test set with other classes than the model's is refused.
  EXPECT_THROW(testModel(model, data({"a", "c"}, {}), 1), std::invalid_argument);
}
