// The test-set bookkeeping behind the train tool's tables (thesis 4.6): accuracy counts
// rejected answers as wrong, the confusion matrix is row-normalised with 3 decimals.
#include <gtest/gtest.h>

#include "sign_hand/eval/evaluation.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// Thesis Table 4.6's row for digit 7 in miniature: 0.905 right, 0.095 taken for 8.
ConfusionMatrix digitsSevenAndEight() {
  ConfusionMatrix m({"6", "7", "8"});
  for (int i = 0; i < 181; ++i) m.add(1, 1, false);
  for (int i = 0; i < 19; ++i) m.add(1, 2, false);
  for (int i = 0; i < 200; ++i) m.add(2, 2, false);
  for (int i = 0; i < 188; ++i) m.add(0, 0, false);
  for (int i = 0; i < 12; ++i) m.add(0, 0, true);  // rejected
  return m;
}

}  // namespace

TEST(ConfusionMatrix, AccuracyCountsRejectedAsWrong) {
  const ConfusionMatrix m = digitsSevenAndEight();
  EXPECT_EQ(m.total(), 600u);
  EXPECT_EQ(m.rejected(), 12u);
  EXPECT_EQ(m.correct(), 569u);
  EXPECT_NEAR(m.accuracyPercent(), 100.0 * 569 / 600, 1e-12);
  EXPECT_NEAR(m.acceptedAccuracyPercent(), 100.0 * 569 / 588, 1e-12);
  EXPECT_EQ(m.rowTotal(0), 200u);
  EXPECT_EQ(m.rowRejected(0), 12u);
  EXPECT_EQ(m.count(1, 2), 19u);
  // A subset of rows (the thesis' digits-only / letters-only tables).
  EXPECT_NEAR(m.accuracyPercent({1, 2}), 100.0 * 381 / 400, 1e-12);
  EXPECT_EQ(m.rejected({1, 2}), 0u);
}

TEST(ConfusionMatrix, FormatsRowsAsFractionsWithThreeDecimals) {
  const ConfusionMatrix m = digitsSevenAndEight();
  const std::string table = m.formatConfusion();
  EXPECT_NE(table.find("0.905"), std::string::npos) << table;
  EXPECT_NE(table.find("0.095"), std::string::npos) << table;
  EXPECT_NE(table.find("0.940"), std::string::npos) << table;  // 188 / 200 for "6"
  EXPECT_NE(table.find("0.060"), std::string::npos) << table;  // its rejections
  EXPECT_NE(table.find("rejected"), std::string::npos) << table;
  EXPECT_EQ(table.find("0.000"), std::string::npos) << "zeros are left blank, as in the thesis\n"
                                                    << table;
  // Restricted to {7}: what went to 8 is "other".
  const std::string sub = m.formatConfusion({1});
  EXPECT_NE(sub.find("other"), std::string::npos) << sub;
  const std::string acc = m.formatAccuracyTable();
  EXPECT_NE(acc.find("90.50"), std::string::npos) << acc;
  EXPECT_NE(acc.find("94.00"), std::string::npos) << acc;
}

TEST(ConfusionMatrix, OutOfRangeClassesThrow) {
  ConfusionMatrix m({"A", "B"});
  EXPECT_THROW(m.add(2, 0, false), std::out_of_range);
  EXPECT_THROW(m.add(0, -1, false), std::out_of_range);
  EXPECT_NO_THROW(m.add(0, -1, true));  // a rejected answer needs no predicted class
}
