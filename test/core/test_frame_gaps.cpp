// FrameGapCounter: the frames a subscriber never received, from gaps in the frame ids; jumps
// back or far ahead are restarts, not losses.
#include <gtest/gtest.h>

#include "sign_hand/source/frame_gaps.h"

using sign_hand::core::FrameGapCounter;

TEST(FrameGaps, CountsMissingIdsAndRuns) {
  FrameGapCounter c;
  for (std::int64_t id : {5, 6, 7, 10, 11, 15}) c.observe(id);
  EXPECT_EQ(c.missing(), 2u + 3u);
  EXPECT_EQ(c.gaps(), 2u);
  EXPECT_EQ(c.restarts(), 0u);
}

TEST(FrameGaps, RestartsAndRepeatsAreNotLosses) {
  FrameGapCounter c(100);
  for (std::int64_t id : {1, 2, 3, 1, 2, 500, 501, 501}) c.observe(id);
  EXPECT_EQ(c.missing(), 0u);
  EXPECT_EQ(c.restarts(), 3u);  // back to 1, ahead to 500, 501 twice
  c.observe(503);
  EXPECT_EQ(c.missing(), 1u);
}
