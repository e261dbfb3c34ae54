#include <gtest/gtest.h>

#include "sign_hand/eval/plots.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

// Geometry of plotConfusionHeatMap for class names of up to 3 characters: the grid starts at
// x = 56, y = 62 with 34-pixel cells.
TEST(EvalPlots, HeatMapShadesCellsByTheirRowFraction) {
  ConfusionMatrix m({"a", "b"});
  for (int i = 0; i < 4; ++i) m.add(0, 0, false);
  m.add(1, 0, false);
  m.add(1, 1, false);
  const RgbImage img = plotConfusionHeatMap(m, "test");
  auto at = [&](int col, int row) { return img.get(56 + col * 34 + 3, 62 + row * 34 + 3); };
  EXPECT_EQ(at(0, 0).r, 8);    // 1.0: the darkest blue
  EXPECT_EQ(at(0, 0).b, 107);
  EXPECT_EQ(at(1, 0).r, 255);  // 0: white
  const Rgb half = at(0, 1);   // 0.5: half way
  EXPECT_NEAR(half.r, (255 + 8) / 2, 1);
  EXPECT_EQ(at(1, 1).r, half.r);
  // No rejections: no "rej" column, so the image ends 20 pixels after two cells.
  EXPECT_EQ(img.width(), 56 + 2 * 34 + 20);
  m.add(1, 1, true);
  EXPECT_EQ(plotConfusionHeatMap(m, "test").width(), 56 + 3 * 34 + 20);
}

TEST(EvalPlots, AccuracyTimePlotNeedsPositiveTimes) {
  const RgbImage img = plotAccuracyTime({{"svm", 0.7, 99.5}, {"knn", 2600, 99.0, true, 1}}, "t");
  EXPECT_EQ(img.width(), 640);
  EXPECT_THROW(plotAccuracyTime({}, "t"), std::invalid_argument);
  EXPECT_THROW(plotAccuracyTime({{"x", 0.0, 50}}, "t"), std::invalid_argument);
}
