// Banded N-dimensional DTW against a brute-force reference, the band's geometry, and the
// LB_Keogh bound and early abandoning that the classifier's exact pruning relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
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
    for (int k = 0; k < dims; ++k)
      s[t * dims + k] = (walk && t > 0 ? s[(t - 1) * dims + k] : 0.0) + g(rng);
  return s;
}

double euclid(const Series& a, int i, const Series& b, int j, int dims) {
  double s = 0.0;
  for (int k = 0; k < dims; ++k)
    s += (a[i * dims + k] - b[j * dims + k]) * (a[i * dims + k] - b[j * dims + k]);
  return std::sqrt(s);
}

// The band's definition, straight from dtw_band.h: 2 |i (N-1) - j (M-1)| <= W.
bool inBand(int i, int j, int m, int n, double radius) {
  if (m == 1 || n == 1) return true;
  const long long m1 = m - 1, n1 = n - 1;
  return 2 * std::llabs(i * n1 - j * m1) <= core::sakoeChibaWidth(m, n, radius);
}

// Textbook O(MN) DTW (thesis Table 5.1) with cells outside the band at +inf.
double referenceDtw(const Series& a, int m, const Series& b, int n, int dims, double radius,
                    bool banded = true) {
  std::vector<double> c(static_cast<std::size_t>(m + 1) * (n + 1), kInf);
  auto at = [&](int i, int j) -> double& { return c[static_cast<std::size_t>(i) * (n + 1) + j]; };
  at(0, 0) = 0.0;
  for (int i = 1; i <= m; ++i)
    for (int j = 1; j <= n; ++j) {
      if (banded && !inBand(i - 1, j - 1, m, n, radius)) continue;
      at(i, j) = euclid(a, i - 1, b, j - 1, dims) +
                 std::min({at(i - 1, j), at(i, j - 1), at(i - 1, j - 1)});
    }
  return at(m, n);
}

double fastDtw(const Series& a, int m, const Series& b, int n, int dims, double radius) {
  std::vector<double> pa, pb;
  core::padFrames(a.data(), m, dims, &pa);
  core::padFrames(b.data(), n, dims, &pb);
  core::DtwRows rows;
  return core::dtwDistance(pa.data(), pb.data(), core::paddedStride(dims),
                           core::sakoeChibaBand(m, n, radius), &rows);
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
            ASSERT_EQ(j >= band.lo[i] && j <= band.hi[i], inBand(i, j, m, n, radius))
                << m << "x" << n << " " << i << "," << j;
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
        SCOPED_TRACE(testing::Message()
                     << m << "x" << n << " dims " << dims << " radius " << radius);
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
    const double lb =
        core::lowerBoundKeogh(pa.data(), env.data(), stride, m, kInf, 1.0, rows.data());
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
  const double partial =
      core::lowerBoundKeogh(pa.data(), env.data(), 24, 30, first * 0.5, 1.0, rows.data());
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
    const double r =
        core::dtwDistanceAbandoning(pa.data(), pb.data(), 24, band,
                                    trial % 3 ? suffix.data() : nullptr, limit, scale, &dp, &bound);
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

// The projection bound (projectedDtwBounds()): never above the DTW, its per-cell costs to come
// make the abandoning DP either exact (bit-identical) or provably above the limit, and on a
// shifted copy it sees the shift that LB_Keogh misses.
TEST(DtwProjectionBound, BoundsTheDistanceAndAbandonsOnlyLosers) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> len(2, 40);
  std::uniform_real_distribution<double> frac(0.5, 1.5), unit(-1.0, 1.0);
  int abandoned = 0, finished = 0, tight = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const int m = len(rng), n = len(rng), dims = trial % 2 ? 66 : 21;
    const int stride = core::paddedStride(dims);
    const Series a = randomSeries(rng, m, dims, true);
    Series b = randomSeries(rng, n, dims, true);
    std::vector<double> shift(dims);
    for (double& v : shift) v = (trial % 3) * 3.0 * unit(rng);
    for (int t = 0; t < n; ++t)
      for (int k = 0; k < dims; ++k) b[t * dims + k] += shift[k];
    std::vector<double> pa, pb, qg, cols, env, rows(m), after, scratch;
    core::padFrames(a.data(), m, dims, &pa);
    core::padFrames(b.data(), n, dims, &pb);
    core::groupRows(pa.data(), m, stride, dims, &qg);
    core::columnFrames(pb.data(), n, stride, dims, &cols);
    const core::DtwBand band = core::sakoeChibaBand(m, n, trial % 5 ? 0.25 : 1.0);
    // Direction: the mean difference (as the classifier), or a random one; unit length.
    std::vector<double> u(stride, 0.0);
    double norm = 0.0;
    for (int k = 0; k < dims; ++k) {
      double d = 0.0;
      for (int i = 0; i < m; ++i) d += a[i * dims + k] / m;
      for (int j = 0; j < n; ++j) d -= b[j * dims + k] / n;
      u[k] = trial % 4 == 3 ? unit(rng) : d;
      norm += u[k] * u[k];
    }
    for (double& v : u) v /= std::sqrt(norm);
    double qmax = 0.0, tmax = 0.0;
    auto norm_of = [&](const double* f) {
      return std::sqrt(std::inner_product(f, f + stride, f, 0.0));
    };
    for (int i = 0; i < m; ++i) qmax = std::max(qmax, norm_of(&pa[i * stride]));
    for (int j = 0; j < n; ++j) tmax = std::max(tmax, norm_of(&pb[j * stride]));
    const bool with_keogh = trial % 2 == 0;
    if (with_keogh) {
      core::templateEnvelope(pb.data(), stride, band, &env);
      core::lowerBoundKeogh(pa.data(), env.data(), stride, m, kInf, 1.0, rows.data());
    }
    const int ld = core::columnStride(n);
    const double lb = core::projectedDtwBounds(
        qg.data(), cols.data(), ld, dims, band, u.data(), 1e-10 * (qmax + tmax),
        with_keogh ? rows.data() : nullptr, &after, &scratch);
    core::DtwRows dp;
    const double exact = core::dtwDistance(pa.data(), pb.data(), stride, band, &dp);
    ASSERT_LE(lb * core::kBoundSafety, exact);
    if (with_keogh) {
      double keogh = 0.0;
      for (double r : rows) keogh += r;
      ASSERT_GE(lb, keogh * core::kBoundSafety);  // the row bounds are its floor
    }
    if (trial % 3 == 2 && lb >= 0.9 * exact) ++tight;
    const double scale = trial % 2 ? 1.0 : m + n;
    const double limit = exact / scale * frac(rng);
    double bound = 0.0;
    const double r = core::dtwDistanceColumnsAbandoningCells(
        pa.data(), stride, cols.data(), ld, dims, band, after.data(), limit, scale, &dp, &bound);
    if (r == kInf) {
      ++abandoned;
      ASSERT_GT(exact / scale, limit);
      ASSERT_LE(bound * core::kBoundSafety, exact);
    } else {
      ++finished;
      ASSERT_EQ(r, exact);  // bit-identical when it runs to the end
    }
  }
  EXPECT_GT(abandoned, 100);
  EXPECT_GT(finished, 100);
  EXPECT_GT(tight, 200);  // of 500 strongly shifted pairs: the shift is seen
}

namespace {

struct Pair {
  int m, n, dims;
  double radius;
  Series a, b;
};

// Random pairs covering unequal lengths, single frames, band edges (radius 0 and 1), the
// 21-D gesture width and widths the kernels handle at run time.
std::vector<Pair> randomPairs(std::uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> len(1, 37);
  std::uniform_real_distribution<double> rad(0.0, 1.0);
  const int widths[] = {1, 3, 4, 5, 21, 24, 30};
  std::vector<Pair> out;
  for (int i = 0; i < count; ++i) {
    Pair p;
    p.m = len(rng);
    p.n = i % 5 == 0 ? p.m : len(rng);
    p.dims = widths[i % 7];
    p.radius = i % 6 == 0 ? 0.0 : i % 6 == 1 ? 1.0 : i % 6 == 2 ? 0.25 : rad(rng);
    p.a = randomSeries(rng, p.m, p.dims, i % 2 == 0);
    p.b = i % 9 == 0 && p.m == p.n ? p.a : randomSeries(rng, p.n, p.dims, i % 2 == 0);
    out.push_back(std::move(p));
  }
  return out;
}

// Everything the kernels compute for one pair, in every layout.
struct KernelResults {
  std::vector<double> values;
};

KernelResults runKernels(const Pair& p) {
  KernelResults r;
  const int stride = core::paddedStride(p.dims);
  std::vector<double> pa, pb, env, cols, qg, eg;
  core::padFrames(p.a.data(), p.m, p.dims, &pa);
  core::padFrames(p.b.data(), p.n, p.dims, &pb);
  core::columnFrames(pb.data(), p.n, stride, p.dims, &cols);
  const core::DtwBand band = core::sakoeChibaBand(p.m, p.n, p.radius);
  core::templateEnvelope(pb.data(), stride, band, &env);
  core::groupRows(pa.data(), p.m, stride, p.dims, &qg);
  core::groupEnvelope(env.data(), p.m, stride, p.dims, &eg);
  core::DtwRows dp;
  const int ld = core::columnStride(p.n);
  const double d = core::dtwDistance(pa.data(), pb.data(), stride, band, &dp);
  r.values.push_back(d);
  r.values.push_back(
      core::dtwDistanceColumns(pa.data(), stride, cols.data(), ld, p.dims, band, &dp));
  std::vector<double> rows(p.m), group_rows(p.m), suffix(p.m + 1, 0.0);
  r.values.push_back(
      core::lowerBoundKeogh(pa.data(), env.data(), stride, p.m, kInf, 1.0, rows.data()));
  r.values.push_back(
      core::lowerBoundKeoghGroups(qg.data(), eg.data(), p.dims, p.m, kInf, 1.0, group_rows.data()));
  r.values.insert(r.values.end(), rows.begin(), rows.end());
  r.values.insert(r.values.end(), group_rows.begin(), group_rows.end());
  for (int i = p.m - 1; i >= 0; --i) suffix[i] = suffix[i + 1] + rows[i];
  for (double limit : {d * 0.7, d * 0.95, d, d * 1.2}) {
    double bound = -1.0;
    r.values.push_back(core::dtwDistanceAbandoning(pa.data(), pb.data(), stride, band,
                                                   suffix.data(), limit, 1.0, &dp, &bound));
    r.values.push_back(bound);
    bound = -1.0;
    r.values.push_back(core::dtwDistanceColumnsAbandoning(
        pa.data(), stride, cols.data(), ld, p.dims, band, suffix.data(), limit, 1.0, &dp, &bound));
    r.values.push_back(bound);
  }
  for (int i = 0; i < p.m; ++i)
    r.values.push_back(
        core::frameDistance(pa.data() + i * stride, pb.data() + (i % p.n) * stride, stride));
  return r;
}

std::vector<std::string> supportedInstructionSets() {
  std::vector<std::string> out;
  for (const char* isa : {"sse2", "avx2", "avx512", "portable"})
    if (core::useDtwInstructionSet(isa)) out.push_back(isa);
  core::useDtwInstructionSet("best");
  return out;
}

}  // namespace

// The layouts of the kernels (columns for the DP, row groups for LB_Keogh) change nothing:
// the same sums in the same order.
TEST(DtwKernels, ColumnAndGroupLayoutsAreBitIdenticalToTheRowLayout) {
  int abandoned = 0;
  for (const Pair& p : randomPairs(21, 600)) {
    SCOPED_TRACE(testing::Message()
                 << p.m << "x" << p.n << " dims " << p.dims << " radius " << p.radius);
    const std::vector<double> v = runKernels(p).values;
    ASSERT_EQ(v[0], v[1]);  // DP: row layout (transposed inside) == column layout
    ASSERT_EQ(v[2], v[3]);  // LB_Keogh: rows == row groups, sum and every row
    for (int i = 0; i < p.m; ++i) ASSERT_EQ(v[4 + i], v[4 + p.m + i]);
    expectClose(referenceDtw(p.a, p.m, p.b, p.n, p.dims, p.radius), v[0]);
    ASSERT_LE(v[2], v[0]);
    for (int k = 0; k < 4; ++k) {
      const std::size_t at = 4 + 2 * p.m + 4 * k;
      ASSERT_EQ(v[at], v[at + 2]);      // abandoning, both layouts
      ASSERT_EQ(v[at + 1], v[at + 3]);  // and the bound they report
      if (v[at] == kInf)
        ++abandoned;
      else
        ASSERT_EQ(v[at], v[0]);
    }
  }
  EXPECT_GT(abandoned, 100);
}

// Every instruction set the machine has (SSE2, AVX2, AVX-512 on x86-64) gives the same bits,
// so a model behaves the same wherever it runs, and exhaustive and pruned search agree
// whichever kernels each uses.
TEST(DtwKernels, EveryInstructionSetGivesTheSameBits) {
  const std::vector<std::string> isas = supportedInstructionSets();
  ASSERT_FALSE(isas.empty());
  const std::vector<Pair> pairs = randomPairs(22, 300);
  std::vector<KernelResults> first;
  ASSERT_TRUE(core::useDtwInstructionSet(isas[0]));
  for (const Pair& p : pairs) first.push_back(runKernels(p));
  for (std::size_t s = 1; s < isas.size(); ++s) {
    ASSERT_TRUE(core::useDtwInstructionSet(isas[s]));
    EXPECT_EQ(core::dtwInstructionSet(), isas[s]);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::vector<double> v = runKernels(pairs[i]).values;
      ASSERT_EQ(v.size(), first[i].values.size());
      for (std::size_t k = 0; k < v.size(); ++k)
        ASSERT_EQ(v[k], first[i].values[k])
            << isas[s] << " vs " << isas[0] << ", pair " << i << ", value " << k;
    }
  }
  core::useDtwInstructionSet("best");
  EXPECT_FALSE(core::useDtwInstructionSet("mmx"));
}

TEST(DtwKernels, GroupLayoutsPadWithZerosThatAddNothing) {
  // 5 rows: the second group holds one row and three padding rows.
  std::mt19937 rng(8);
  const Series a = randomSeries(rng, 5, 21, true), b = randomSeries(rng, 9, 21, true);
  std::vector<double> pa, pb, env, qg, eg, cols;
  core::padFrames(a.data(), 5, 21, &pa);
  core::padFrames(b.data(), 9, 21, &pb);
  core::groupRows(pa.data(), 5, 24, 21, &qg);
  ASSERT_EQ(qg.size(), 2u * 21 * 4);
  for (int k = 0; k < 21; ++k) {
    EXPECT_EQ(qg[k * 4 + 2], a[2 * 21 + k]);  // row 2, value k
    EXPECT_EQ(qg[(21 + k) * 4 + 0], a[4 * 21 + k]);
    for (int r = 1; r < 4; ++r) EXPECT_EQ(qg[(21 + k) * 4 + r], 0.0);
  }
  core::columnFrames(pb.data(), 9, 24, 21, &cols);
  for (int n = 1; n <= 40; ++n) {  // room for a group of eight starting at the last frame
    EXPECT_GE(core::columnStride(n), n + 7);
    EXPECT_EQ(core::columnStride(n) % 4, 0);
  }
  const int ld = core::columnStride(9);
  ASSERT_EQ(cols.size(), 21u * ld);
  EXPECT_EQ(cols[5 * ld + 7], b[7 * 21 + 5]);
  for (int j = 9; j < ld; ++j) EXPECT_EQ(cols[5 * ld + j], 0.0);
  const core::DtwBand band = core::sakoeChibaBand(5, 9, 0.25);
  core::templateEnvelope(pb.data(), 24, band, &env);
  core::groupEnvelope(env.data(), 5, 24, 21, &eg);
  std::vector<double> rows(5), group_rows(5);
  EXPECT_EQ(core::lowerBoundKeogh(pa.data(), env.data(), 24, 5, kInf, 1.0, rows.data()),
            core::lowerBoundKeoghGroups(qg.data(), eg.data(), 21, 5, kInf, 1.0, group_rows.data()));
  EXPECT_EQ(rows, group_rows);
}

TEST(DtwKernels, GroupBoundStopsAfterTheGroupThatBeatsTheBest) {
  std::mt19937 rng(6);
  const Series a = randomSeries(rng, 30, 21, false), b = randomSeries(rng, 30, 21, false);
  std::vector<double> pa, pb, env, qg, eg, rows(30);
  core::padFrames(a.data(), 30, 21, &pa);
  core::padFrames(b.data(), 30, 21, &pb);
  const core::DtwBand band = core::sakoeChibaBand(30, 30, 0.25);
  core::templateEnvelope(pb.data(), 24, band, &env);
  core::groupRows(pa.data(), 30, 24, 21, &qg);
  core::groupEnvelope(env.data(), 30, 24, 21, &eg);
  const double full =
      core::lowerBoundKeoghGroups(qg.data(), eg.data(), 21, 30, kInf, 1.0, rows.data());
  const double first_group = ((rows[0] + rows[1]) + rows[2]) + rows[3];
  const double partial =
      core::lowerBoundKeoghGroups(qg.data(), eg.data(), 21, 30, rows[0] * 0.5, 1.0, rows.data());
  EXPECT_EQ(partial, first_group);
  EXPECT_LT(partial, full);
}

namespace {

// The spotter's former open-end DP (gesture_spotter.cpp before it called dtwOpenEndTotals()),
// kept as the reference: unpadded frames, the local cost summed in plain order.
std::vector<double> formerOpenEndCosts(const Series& q, int m, const Series& t, int n, int d) {
  std::vector<double> prev(static_cast<std::size_t>(n + 1), kInf), cur(prev.size(), kInf);
  prev[0] = 0.0;
  for (int i = 1; i <= m; ++i) {
    cur[0] = kInf;
    for (int j = 1; j <= n; ++j) {
      double s2 = 0.0;
      for (int k = 0; k < d; ++k) {
        const double x = q[(i - 1) * d + k] - t[(j - 1) * d + k];
        s2 += x * x;
      }
      cur[j] = std::sqrt(s2) + std::min({prev[j - 1], prev[j], cur[j - 1]});
    }
    std::swap(prev, cur);
  }
  std::vector<double> cost(static_cast<std::size_t>(n));
  for (int j = 1; j <= n; ++j) cost[j - 1] = prev[j] / static_cast<double>(m + j);
  return cost;
}

}  // namespace

TEST(DtwOpenEnd, EqualsTheSpottersFormerCostsAndTheFullBandDistance) {
  std::mt19937 rng(11);
  std::vector<double> scratch, totals, qp, tp;
  core::DtwRows rows;
  for (int trial = 0; trial < 60; ++trial) {
    const int dims = 1 + trial % 23, m = 1 + trial % 9, n = 1 + (trial * 7) % 11;
    const Series q = randomSeries(rng, m, dims, true), t = randomSeries(rng, n, dims, true);
    core::padFrames(q.data(), m, dims, &qp);
    core::padFrames(t.data(), n, dims, &tp);
    const int stride = core::paddedStride(dims);
    core::dtwOpenEndTotals(qp.data(), m, tp.data(), n, stride, &scratch, &totals);
    ASSERT_EQ(totals.size(), static_cast<std::size_t>(n));
    const std::vector<double> former = formerOpenEndCosts(q, m, t, n, dims);
    for (int j = 1; j <= n; ++j) {
      // The same DP; only the local cost's summation order differs (four accumulators).
      const double scaled = totals[j - 1] / static_cast<double>(m + j);
      EXPECT_NEAR(scaled, former[j - 1], 1e-12 * std::max(1.0, former[j - 1]))
          << "trial " << trial << " j " << j;
      EXPECT_NEAR(totals[j - 1], referenceDtw(q, m, t, j, dims, 1.0, false),
                  1e-12 * std::max(1.0, totals[j - 1]));
    }
    // The whole template: bit for bit the banded DP over the whole matrix.
    EXPECT_EQ(totals.back(), core::dtwDistance(qp.data(), tp.data(), stride,
                                               core::sakoeChibaBand(m, n, 1.0), &rows))
        << "trial " << trial;
  }
}
