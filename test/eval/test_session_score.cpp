#include <gtest/gtest.h>

#include "sign_hand/eval/session_score.h"

using namespace sign_hand::eval;

TEST(SessionScore, CountsEachOutcome) {
  std::vector<TruthSpan> truth = {{0, 99, "1"},    {100, 149, ""},  {150, 249, "2"}, {250, 299, ""},
                                  {300, 399, "3"}, {400, 499, "4"}, {500, 599, "5"}};
  std::vector<RecognitionEvent> events = {
      {20, "1", false},   // correct
      {60, "1", false},   // duplicate in span 1
      {120, "7", false},  // in a transition: spurious
      {200, "9", false},  // wrong
      {210, "2", false},  // after the wrong one: a duplicate, not a rescue
      {350, "", true},    // rejected only
      // span 4: missed
      {510, "", true},    // rejected, then
      {530, "5", false},  // correct
      {900, "5", false},  // outside every span: spurious
  };
  SessionScore s = scoreSession(truth, events);
  EXPECT_EQ(s.spans, 5);
  EXPECT_EQ(s.correct, 2);
  EXPECT_EQ(s.wrong, 1);
  EXPECT_EQ(s.rejected, 1);
  EXPECT_EQ(s.missed, 1);
  EXPECT_EQ(s.spurious, 2);
  EXPECT_EQ(s.duplicates, 2);
  EXPECT_DOUBLE_EQ(s.accuracyPercent(), 40.0);
  EXPECT_EQ(s.expected, (std::vector<std::string>{"1", "2", "3", "4", "5"}));
  EXPECT_EQ(s.recognised.size(), 7u);
}

TEST(SessionScore, EventBeforeFirstSpanIsSpurious) {
  SessionScore s = scoreSession({{10, 20, "A"}}, {{5, "A", false}, {15, "A", false}});
  EXPECT_EQ(s.spurious, 1);
  EXPECT_EQ(s.correct, 1);
}

TEST(LatencyStats, MedianAndP99ByNearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  LatencyStats st = latencyStats(v);
  EXPECT_EQ(st.count, 100u);
  EXPECT_DOUBLE_EQ(st.median, 50.0);
  EXPECT_DOUBLE_EQ(st.p99, 99.0);
  EXPECT_DOUBLE_EQ(st.max, 100.0);
  EXPECT_EQ(latencyStats({}).count, 0u);
}
