// The series transforms the DTW applies before matching: GRT's smoothing (block averaging)
// and the per-sample normalisations.
#include <gtest/gtest.h>

#include <cmath>

#include "sign_hand/dynamic/time_series.h"

namespace core = sign_hand::core;

namespace {

core::TimeSeries series1d(const std::vector<double>& v) {
  core::TimeSeries s;
  s.dims = 1;
  s.data = v;
  return s;
}

}  // namespace

TEST(TimeSeries, LayoutIsFramesTimesDimensions) {
  core::TimeSeries s(3, 2);
  EXPECT_EQ(s.length(), 3);
  s.frame(1)[1] = 5.0;
  EXPECT_EQ(s.data[3], 5.0);
  const double f[2] = {7.0, 8.0};
  s.append(f);
  EXPECT_EQ(s.length(), 4);
  EXPECT_EQ(s.frame(3)[0], 7.0);
  EXPECT_TRUE(s.finite());
  s.data[0] = std::nan("");
  EXPECT_FALSE(s.finite());
  s.data[0] = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(s.finite());
}

TEST(TimeSeries, BlockAverageIsGrtSmoothing) {
  // GRT DTW::smoothData: means of consecutive blocks of `factor` frames, the partial last
  // block averaged on its own.
  const core::TimeSeries s = series1d({1, 2, 3, 4, 5, 6, 10});
  EXPECT_EQ(core::blockAverage(s, 3).data, (std::vector<double>{2, 5, 10}));
  EXPECT_EQ(core::blockAverage(s, 2).data, (std::vector<double>{1.5, 3.5, 5.5, 10}));
  EXPECT_EQ(core::blockAverage(s, 7).data, (std::vector<double>{31.0 / 7}));
  // factor 1, or a series shorter than the factor: unchanged (as GRT).
  EXPECT_EQ(core::blockAverage(s, 1).data, s.data);
  EXPECT_EQ(core::blockAverage(s, 8).data, s.data);
  // 30 frames, the thesis' factor 5: 6 frames; per dimension.
  core::TimeSeries two(30, 2);
  for (int t = 0; t < 30; ++t) two.frame(t)[0] = t, two.frame(t)[1] = -t;
  const core::TimeSeries six = core::blockAverage(two, 5);
  ASSERT_EQ(six.length(), 6);
  EXPECT_EQ(six.dims, 2);
  EXPECT_EQ(six.frame(0)[0], 2.0);
  EXPECT_EQ(six.frame(5)[1], -27.0);
  EXPECT_THROW(core::blockAverage(s, 0), std::invalid_argument);
}

TEST(TimeSeries, Normalisations) {
  core::TimeSeries s(4, 2);
  const double v[4][2] = {{1, 10}, {2, 10}, {4, 10}, {5, 10}};
  for (int t = 0; t < 4; ++t) s.frame(t)[0] = v[t][0], s.frame(t)[1] = v[t][1];

  core::TimeSeries offset = s;
  core::normaliseSeries(core::SeriesNormalisation::kOffsetFirstFrame, &offset);
  EXPECT_EQ(offset.data, (std::vector<double>{0, 0, 1, 0, 3, 0, 4, 0}));

  core::TimeSeries z = s;
  core::normaliseSeries(core::SeriesNormalisation::kZNormalise, &z);
  // Dimension 0: mean 3, sample deviation sqrt(10 / 3). Dimension 1 is constant: centred only.
  const double sd = std::sqrt(10.0 / 3.0);
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(z.frame(t)[0], (v[t][0] - 3.0) / sd, 1e-15);
    EXPECT_EQ(z.frame(t)[1], 0.0);
  }

  core::TimeSeries none = s;
  core::normaliseSeries(core::SeriesNormalisation::kNone, &none);
  EXPECT_EQ(none.data, s.data);

  for (auto n : {core::SeriesNormalisation::kNone, core::SeriesNormalisation::kOffsetFirstFrame,
                 core::SeriesNormalisation::kZNormalise})
    EXPECT_EQ(core::parseSeriesNormalisation(core::seriesNormalisationName(n)), n);
  EXPECT_THROW(core::parseSeriesNormalisation("minmax"), std::invalid_argument);
}
