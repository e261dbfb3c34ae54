// Spotting precision and recall (eval/gesture_spotting_score.h) on hand-worked cases.
#include <gtest/gtest.h>

#include "sign_hand/eval/gesture_spotting_score.h"

using namespace sign_hand::eval;

TEST(GestureSpottingScore, CountsCorrectWrongMissedFalseAlarmsAndDuplicates) {
  const std::vector<FrameSpan> truth = {{100, 699, "grab"}, {1000, 1599, "no"}, {2000, 2599, "ok"}};
  const std::vector<FrameSpan> reports = {
      {150, 650, "grab"},    // 501 frames inside grab: correct
      {400, 690, "grab"},    // grab again: duplicate
      {1100, 1500, "good"},  // inside no, wrong label: wrong
      {1700, 1900, "L"},     // overlaps nothing: false alarm
                             // ok: no report -> missed
  };
  const SpottingScore s = scoreSpotting(truth, reports);
  EXPECT_EQ(s.spans, 3);
  EXPECT_EQ(s.reports, 4);
  EXPECT_EQ(s.correct, 1);
  EXPECT_EQ(s.duplicates, 1);
  EXPECT_EQ(s.wrong, 1);
  EXPECT_EQ(s.false_alarms, 1);
  EXPECT_EQ(s.missed, 1);
  EXPECT_DOUBLE_EQ(s.precisionPercent(), 25.0);        // 1 / 4
  EXPECT_NEAR(s.recallPercent(), 100.0 / 3.0, 1e-12);  // 1 / 3
}

TEST(GestureSpottingScore, AReportMustOverlapHalfOfTheShorterSpan) {
  const std::vector<FrameSpan> truth = {{100, 699, "come"}};
  // 100 of its 300 frames overlap: a third of the shorter (the report) -> false alarm.
  EXPECT_EQ(scoreSpotting(truth, {{600, 899, "come"}}).false_alarms, 1);
  // 150 of 300: half -> counts.
  EXPECT_EQ(scoreSpotting(truth, {{550, 849, "come"}}).correct, 1);
  // Each report goes to the span it overlaps most.
  const std::vector<FrameSpan> two = {{0, 99, "one"}, {100, 199, "four"}};
  const SpottingScore s = scoreSpotting(two, {{60, 190, "four"}});
  EXPECT_EQ(s.correct, 1);
  EXPECT_EQ(s.missed, 1);
}

TEST(GestureSpottingScore, EmptyInputsAndAdding) {
  SpottingScore total;
  EXPECT_EQ(total.precisionPercent(), 0.0);
  EXPECT_EQ(total.recallPercent(), 0.0);
  total.add(scoreSpotting({{0, 9, "a"}}, {{0, 9, "a"}}));
  total.add(scoreSpotting({{0, 9, "b"}}, {}));
  EXPECT_EQ(total.spans, 2);
  EXPECT_EQ(total.correct, 1);
  EXPECT_EQ(total.missed, 1);
  EXPECT_EQ(total.expected, (std::vector<std::string>{"a", "b"}));
}
