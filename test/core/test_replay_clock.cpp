#include <gtest/gtest.h>

#include "sign_hand/source/replay_clock.h"

using sign_hand::core::ReplayClock;

TEST(ReplayClock, RealTimeKeepsRecordedSpacing) {
  ReplayClock c(1.0);
  EXPECT_DOUBLE_EQ(c.due(10.0, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(c.due(10.5, 999.0), 100.5);  // "now" only anchors the first frame
  EXPECT_DOUBLE_EQ(c.due(11.0, 0.0), 101.0);
}

TEST(ReplayClock, RateScalesTime) {
  ReplayClock c(2.0);
  c.due(0.0, 50.0);
  EXPECT_DOUBLE_EQ(c.due(0.4, 0.0), 50.2);
}

TEST(ReplayClock, AsFastAsPossibleUsesNow) {
  ReplayClock c(0.0);
  EXPECT_DOUBLE_EQ(c.due(5.0, 7.0), 7.0);
  EXPECT_DOUBLE_EQ(c.due(6.0, 7.25), 7.25);
}

TEST(ReplayClock, BackwardsOrLongGapReanchorsOneFrameLater) {
  ReplayClock c(1.0, 0.01, 0.5);
  c.due(3.0, 100.0);
  EXPECT_DOUBLE_EQ(c.due(3.1, 0.0), 100.1);
  EXPECT_NEAR(c.due(1.0, 0.0), 100.11, 1e-12);  // loop back to the start
  EXPECT_NEAR(c.due(1.02, 0.0), 100.13, 1e-12);
  EXPECT_NEAR(c.due(60.0, 0.0), 100.14, 1e-12);  // a gap longer than max_gap
}

TEST(ReplayClock, IdsStayIncreasingAcrossLoops) {
  ReplayClock c(1.0);
  EXPECT_EQ(c.mapId(5), 5);
  EXPECT_EQ(c.mapId(6), 6);
  EXPECT_EQ(c.mapId(1), 7);  // restart: shifted past the last id
  EXPECT_EQ(c.idOffset(), 6);
  EXPECT_EQ(c.mapId(2), 8);
  EXPECT_EQ(c.mapId(100), 106);
}
