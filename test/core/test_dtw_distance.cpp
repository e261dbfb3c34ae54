// Banded N-dimensional DTW against a brute-force reference, the band's geometry, and the
// LB_Keogh bound and early abandoning that the classifier's exact pruning relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sign_hand/dynamic/dtw_band.h"
#include "sign_hand/dynamic/dtw_distance.h"

namespace core = sign_hand::core;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Series = std::vector<double>;  // length x dims, unpadded

Series randomSeries(std::mt19937& rng, int length, int dims, bool walk) {
  std::normal_distribution<double> g(0.0, 1.0);
  Series s(static_cast<std::size_t>(length) * dims);
  for (int t = 0; t < length; ++t)
    for (int k = 0; k < dims; ++k) s[t * dims + k] = (walk && t > 0 ? s[(t - 1) * dims + k] : 0.0) + g(rng);
  return s;
}

double euclid(const Series& a, int i, const Series& b, int j, int dims) {
  double s = 0.0;
  for (int k = 0; k < dims; ++k) s += (a[i * dims + k] - b[j * dims + k]) * (a[i * dims + k] - b[j * dims + k]);
  return std::sqrt(s);
}

// The band's definition, straight from dtw_band.h: 2 |i (N-1) - j (M-1)| <= W.
bool inBand(int i, int j, int m, int n, double radius) {
  if (m == 1 || n == 1) return true;
  const long long m1 = m - 1, n1 = n - 1;
  return 2 * std::llabs(i * n1 - j * m1) <= core::sakoeChibaWidth(m, n, radius);
}

// Textbook O(MN) DTW (thesis Table 5.1) with cells outside the band at +inf.
double referenceDtw(const Series& a, int m, const Series& b, int n, int dims, double radius, bool banded = true) {
  std::vector<double> c(static_cast<std::size_t>(m + 1) * (n + 1), kInf);
  auto at = [&](int i, int j) -> double& { return c[static_cast<std::size_t>(i) * (n + 1) + j]; };
  at(0, 0) = 0.0;
  for (int i = 1; i <= m; ++i)
    for (int j = 1; j <= n; ++j) {
      if (banded && !inBand(i - 1, j - 1, m, n, radius)) continue;
      at(i, j) = euclid(a, i - 1, b, j - 1, dims) + std::min({at(i - 1, j), at(i, j - 1), at(i - 1, j - 1)});
    }
  return at(m, n);
}

double fastDtw(const Series& a, int m, const Series& b, int n, int dims, double radius) {
  std::vector<double> pa, pb;
  core::padFrames(a.data(), m, dims, &pa);
  core::padFrames(b.data(), n, dims, &pb);
  core::DtwRows rows;
  return core::dtwDistance(pa.data(), pb.data(), core::paddedStride(dims), core::sakoeChibaBand(m, n, radius), &rows);
}

void expectClose(double expected, double actual) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::max(1.0, std::fabs(expected)));
}

}  // namespace

TEST(DtwBand, WindowsMatchTheDefinitionAndAlwaysAdmitAPath) {
  for (double radius : {0.0, 0.05, 0.1, 0.25, 0.5, 1.0})
    for (int m = 1; m <= 40; ++m)
      for (int n = 1; n <= 40; ++n) {
        const core::DtwBand band = core::sakoeChibaBand(m, n, radius);
        ASSERT_EQ(band.lo[0], 0);
        ASSERT_EQ(band.hi[m - 1], n - 1);
        for (int i = 0; i < m; ++i) {
          ASSERT_LE(band.lo[i], band.hi[i]) << m << "x" << n << " r" << radius << " row " << i;
          for (int j = 0; j < n; ++j)
            ASSERT_EQ(j >= band.lo[i] && j <= band.hi[i], inBand(i, j, m, n, radius)) << m << "x" << n << " " << i << "," << j;
          if (i > 0) {
            // Windows move right and consecutive rows touch: a monotone path exists.
            ASSERT_GE(band.lo[i], band.lo[i - 1]);
            ASSERT_GE(band.hi[i], band.hi[i - 1]);
            ASSERT_LE(band.lo[i], band.hi[i - 1] + 1);
          }
        }
        // Symmetric: the band of the swapped pair is the transpose.
        const core::DtwBand t = core::sakoeChibaBand(n, m, radius);
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < n; ++j)
            ASSERT_EQ(j >= band.lo[i] && j <= band.hi[i], i >= t.lo[j] && i <= t.hi[j]);
      }
}

TEST(DtwBand, WidthIsTheRadiusWithTheFloorsThatKeepAPath) {
  EXPECT_EQ(core::sakoeChibaWidth(30, 30, 0.25), 421);  // ceil(2 * 0.25 * 29 * 29) = ceil(420.5)
  EXPECT_EQ(core::sakoeChibaWidth(15, 16, 0.05), 21);   // exactly 21, despite 0.05's rounding
  EXPECT_EQ(core::sakoeChibaWidth(30, 30, 0.0), 29);    // the floor: N - 1
  EXPECT_EQ(core::sakoeChibaWidth(10, 40, 0.0), 39);
  EXPECT_EQ(core::sakoeChibaWidth(40, 10, 0.0), 39);
}

TEST(DtwBand, RadiusZeroIsTheDiagonalAndRadiusOneTheWholeMatrix) {
  const core::DtwBand diagonal = core::sakoeChibaBand(30, 30, 0.0);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(diagonal.lo[i], i);
    EXPECT_EQ(diagonal.hi[i], i);
  }
  const core::DtwBand full = core::sakoeChibaBand(17, 29, 1.0);
  EXPECT_EQ(full.cells(), 17 * 29);
  EXPECT_THROW(core::sakoeChibaBand(0, 5, 0.2), std::invalid_argument);
  EXPECT_THROW(core::sakoeChibaBand(5, 5, 1.5), std::invalid_argument);
  EXPECT_THROW(core::sakoeChibaBand(5, 5, std::nan("")), std::invalid_argument);
}

TEST(DtwDistance, MatchesBruteForceOnRandomSeries) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> len(1, 35);
  for (int dims : {1, 3, 21})
    for (double radius : {0.0, 0.1, 0.25, 0.6, 1.0})
      for (int trial = 0; trial < 40; ++trial) {
        const int m = len(rng), n = trial % 4 == 0 ? m : len(rng);
        const Series a = randomSeries(rng, m, dims, trial % 2 == 0);
        const Series b = randomSeries(rng, n, dims, trial % 2 == 0);
        SCOPED_TRACE(testing::Message() << m << "x" << n << " dims " << dims << " radius " << radius);
        expectClose(referenceDtw(a, m, b, n, dims, radius), fastDtw(a, m, b, n, dims, radius));
      }
}

TEST(DtwDistance, RadiusZeroOnEqualLengthsIsLockStepEuclidean) {
  std::mt19937 rng(11);
  for (int dims : {1, 21}) {
    const Series a = randomSeries(rng, 30, dims, true), b = randomSeries(rng, 30, dims, true);
    double lockstep = 0.0;
    for (int t = 0; t < 30; ++t) lockstep += euclid(a, t, b, t, dims);
    expectClose(lockstep, fastDtw(a, 30, b, 30, dims, 0.0));
  }
}

TEST(DtwDistance, RadiusOneIsUnconstrainedDtw) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 30; ++trial) {
    const int m = 5 + trial, n = 40 - trial;
    const Series a = randomSeries(rng, m, 21, true), b = randomSeries(rng, n, 21, true);
    expectClose(referenceDtw(a, m, b, n, 21, 1.0, /*banded=*/false), fastDtw(a, m, b, n, 21, 1.0));
  }
}

TEST(DtwDistance, KnownSmallCase) {
  // 1-D: a = 0 1 2, b = 0 2. Best path (0,0) (1,0)|(1,1) (2,1): |0-0| + |1-2| or |1-0| + |2-2|.
  const Series a = {0, 1, 2}, b = {0, 2};
  EXPECT_DOUBLE_EQ(fastDtw(a, 3, b, 2, 1, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(fastDtw(a, 3, a, 3, 1, 0.0), 0.0);
  // A single frame is matched against every frame of the other series.
  const Series one = {1};
  EXPECT_DOUBLE_EQ(fastDtw(one, 1, a, 3, 1, 0.25), 1.0 + 0.0 + 1.0);
}

// The property the exact pruning rests on: in floating point, not only in exact arithmetic.
TEST(DtwLowerBound, NeverExceedsTheDistance) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> len(1, 35);
  std::uniform_real_distribution<double> rad(0.0, 1.0);
  int tight = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int dims = trial % 3 == 0 ? 1 : 21;
    const int m = len(rng), n = len(rng);
    const double radius = trial % 5 == 0 ? 0.25 : rad(rng);
    // Near-identical series make the bound nearly tight, where rounding would show.
    const Series a = randomSeries(rng, m, dims, true);
    Series b = randomSeries(rng, n, dims, true);
    if (trial % 2 == 0 && m == n) b = a;
    std::vector<double> pa, pb, env;
    core::padFrames(a.data(), m, dims, &pa);
    core::padFrames(b.data(), n, dims, &pb);
    const int stride = core::paddedStride(dims);
    const core::DtwBand band = core::sakoeChibaBand(m, n, radius);
    core::templateEnvelope(pb.data(), stride, band, &env);
    std::vector<double> rows(m);
    core::DtwRows dp;
    const double lb = core::lowerBoundKeogh(pa.data(), env.data(), stride, m, kInf, 1.0, rows.data());
    const double d = core::dtwDistance(pa.data(), pb.data(), stride, band, &dp);
    ASSERT_LE(lb, d) << "trial " << trial;
    double sum = 0.0;
    for (double r : rows) sum += r;
    ASSERT_EQ(sum, lb);  // with no best to beat, every row is summed
    if (lb == d) ++tight;
  }
  EXPECT_GT(tight, 0);  // identical pairs: bound and distance both exactly 0
}

TEST(DtwLowerBound, StopsSummingOnceTheBestIsBeaten) {
  std::mt19937 rng(5);
  const Series a = randomSeries(rng, 30, 21, false), b = randomSeries(rng, 30, 21, false);
  std::vector<double> pa, pb, env, rows(30);
  core::padFrames(a.data(), 30, 21, &pa);
  core::padFrames(b.data(), 30, 21, &pb);
  const core::DtwBand band = core::sakoeChibaBand(30, 30, 0.25);
  core::templateEnvelope(pb.data(), 24, band, &env);
  const double full = core::lowerBoundKeogh(pa.data(), env.data(), 24, 30, kInf, 1.0, rows.data());
  const double first = rows[0];
  const double partial = core::lowerBoundKeogh(pa.data(), env.data(), 24, 30, first * 0.5, 1.0, rows.data());
  EXPECT_DOUBLE_EQ(partial, first);
  EXPECT_LT(partial, full);
}

TEST(DtwAbandoning, EitherExactOrProvablyAboveTheLimit) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> len(2, 35);
  std::uniform_real_distribution<double> frac(0.5, 1.5);
  int abandoned = 0, finished = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int m = len(rng), n = len(rng), dims = 21;
    const Series a = randomSeries(rng, m, dims, true), b = randomSeries(rng, n, dims, true);
    std::vector<double> pa, pb, env, rows(m), suffix(m + 1);
    core::padFrames(a.data(), m, dims, &pa);
    core::padFrames(b.data(), n, dims, &pb);
    const core::DtwBand band = core::sakoeChibaBand(m, n, 0.25);
    core::templateEnvelope(pb.data(), 24, band, &env);
    core::lowerBoundKeogh(pa.data(), env.data(), 24, m, kInf, 1.0, rows.data());
    suffix[m] = 0.0;
    for (int i = m - 1; i >= 0; --i) suffix[i] = suffix[i + 1] + rows[i];
    core::DtwRows dp;
    const double exact = core::dtwDistance(pa.data(), pb.data(), 24, band, &dp);
    const double scale = trial % 2 ? 1.0 : m + n;
    const double limit = exact / scale * frac(rng);
    double bound = 0.0;
    const double r = core::dtwDistanceAbandoning(pa.data(), pb.data(), 24, band, trial % 3 ? suffix.data() : nullptr,
                                                 limit, scale, &dp, &bound);
    if (r == kInf) {
      ++abandoned;
      ASSERT_GT(exact / scale, limit);
      ASSERT_LE(bound, exact * (1 + 1e-12));
    } else {
      ++finished;
      ASSERT_EQ(r, exact);  // bit-identical when it runs to the end
    }
  }
  EXPECT_GT(abandoned, 100);
  EXPECT_GT(finished, 100);
}
