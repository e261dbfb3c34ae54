// The single-precision screen of the large DTW search (dtw_screen.h): a lower bound of the
// exact double DP in floating point, for near-identical series (where |q|^2 + |t|^2 - 2 q.t
// cancels), large and small magnitudes and shifted series; tight enough to be worth it; and it
// gives up only on series that really exceed the limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_distance.h"
#include "sign_hand/dynamic/dtw_embedding.h"
#include "sign_hand/dynamic/dtw_screen.h"

namespace core = sign_hand::core;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Pair {
  int m, n, dims;
  std::vector<double> a, b;  // padded frames (paddedStride(dims))
};

// Random walks of `scale`; b is a near copy of a (noise 1e-6 of the scale) in one case of four,
// else an independent walk, shifted in one case of three.
Pair randomPair(std::mt19937& rng, int trial) {
  std::uniform_int_distribution<int> len(2, 40);
  std::normal_distribution<double> g(0.0, 1.0);
  const double scales[] = {1e-3, 1.0, 1e3};
  const double scale = scales[trial % 3];
  Pair p;
  p.dims = trial % 2 ? 66 : (trial % 4 == 0 ? 21 : 7);
  const bool copy = trial % 4 == 1;
  p.m = len(rng);
  p.n = copy ? p.m : len(rng);
  const int stride = core::paddedStride(p.dims);
  auto walk = [&](int length) {
    std::vector<double> s(static_cast<std::size_t>(length) * stride, 0.0);
    for (int t = 0; t < length; ++t)
      for (int k = 0; k < p.dims; ++k)
        s[t * stride + k] = (t > 0 ? s[(t - 1) * stride + k] : 5.0 * scale) + scale * g(rng);
    return s;
  };
  p.a = walk(p.m);
  if (copy) {
    p.b = p.a;
    for (int t = 0; t < p.n; ++t)
      for (int k = 0; k < p.dims; ++k) p.b[t * stride + k] += 1e-6 * scale * g(rng);
  } else {
    p.b = walk(p.n);
    if (trial % 3 == 2)
      for (int k = 0; k < p.dims; ++k) {
        const double shift = 3.0 * scale * g(rng);
        for (int t = 0; t < p.n; ++t) p.b[t * stride + k] += shift;
      }
  }
  return p;
}

struct Screened {
  std::vector<float> q, qn, qcols, qcn, t, tn;
};

Screened screenForms(const Pair& p) {
  const int stride = core::paddedStride(p.dims);
  Screened s;
  core::screenRows(p.a.data(), p.m, stride, p.dims, &s.q, &s.qn);
  core::screenColumns(p.a.data(), p.m, stride, p.dims, &s.qcols, &s.qcn);
  core::screenColumns(p.b.data(), p.n, stride, p.dims, &s.t, &s.tn);
  return s;
}

double maxNorm(const std::vector<double>& frames, int length, int stride) {
  double m = 0.0;
  for (int i = 0; i < length; ++i) {
    double s = 0.0;
    for (int k = 0; k < stride; ++k) s += frames[i * stride + k] * frames[i * stride + k];
    m = std::max(m, std::sqrt(s));
  }
  return m;
}

}  // namespace

TEST(DtwScreen, BoundsTheExactDpAndIsTight) {
  std::mt19937 rng(41);
  int tight = 0, counted = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const Pair p = randomPair(rng, trial);
    const int stride = core::paddedStride(p.dims);
    const core::DtwBand band = core::sakoeChibaBand(p.m, p.n, trial % 5 ? 0.25 : 1.0);
    core::DtwRows rows;
    const double exact = core::dtwDistance(p.a.data(), p.b.data(), stride, band, &rows);
    const Screened s = screenForms(p);
    core::ScreenBuffers buffers;
    const double screen =
        core::screenDtw(s.q.data(), s.qn.data(), s.t.data(), s.tn.data(), core::screenStride(p.n),
                        p.dims, band, nullptr, kInf, 1.0, &buffers, nullptr);
    ASSERT_LE(screen * core::kBoundSafety, exact) << "trial " << trial;
    ASSERT_GE(screen, 0.0);
    // Tight where the distance is not lost in the cancellation (not the near copies).
    if (trial % 4 != 1) {
      ++counted;
      if (screen >= 0.999 * exact) ++tight;
    }
  }
  EXPECT_GE(tight, counted * 95 / 100);
}

TEST(DtwScreen, GivesUpOnlyOnSeriesAboveTheLimit) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> frac(0.5, 1.5);
  int abandoned = 0, finished = 0;
  for (int trial = 0; trial < 800; ++trial) {
    const Pair p = randomPair(rng, trial);
    const int stride = core::paddedStride(p.dims);
    const core::DtwBand band = core::sakoeChibaBand(p.m, p.n, 0.25);
    core::DtwRows rows;
    const double exact = core::dtwDistance(p.a.data(), p.b.data(), stride, band, &rows);
    const Screened s = screenForms(p);
    const double scale = trial % 2 ? 1.0 : p.m + p.n;
    const double limit = exact / scale * frac(rng);
    // With the projection bounds of what follows each cell (mean-difference direction), as the
    // classifier uses them.
    std::vector<double> u(stride, 0.0), alpha(p.m), beta(p.n), after, scratch;
    double norm = 0.0;
    for (int k = 0; k < p.dims; ++k) {
      for (int i = 0; i < p.m; ++i) u[k] += p.a[i * stride + k] / p.m;
      for (int j = 0; j < p.n; ++j) u[k] -= p.b[j * stride + k] / p.n;
      norm += u[k] * u[k];
    }
    const double* cell_after = nullptr;
    if (norm > 0.0 && trial % 3 != 0) {
      for (double& v : u) v /= std::sqrt(norm);
      core::screenProject(s.qcols.data(), p.m, s.t.data(), p.n, p.dims, u.data(), alpha.data(),
                          beta.data());
      const double norms = maxNorm(p.a, p.m, stride) + maxNorm(p.b, p.n, stride);
      const double lb = core::projectedDtwBoundsFrom(
          alpha.data(), beta.data(), band, 1e-10 * norms + (p.dims + 4) * norms / (1 << 24),
          nullptr, &after, &scratch);
      ASSERT_LE(lb * core::kBoundSafety, exact) << "trial " << trial;
      cell_after = after.data();
    }
    core::ScreenBuffers buffers;
    double bound = 0.0;
    const double r =
        core::screenDtw(s.q.data(), s.qn.data(), s.t.data(), s.tn.data(), core::screenStride(p.n),
                        p.dims, band, cell_after, limit, scale, &buffers, &bound);
    if (r == kInf) {
      ++abandoned;
      EXPECT_GT(exact, limit * scale) << "trial " << trial;
      EXPECT_LE(bound * core::kBoundSafety, exact);
    } else {
      ++finished;
      EXPECT_LE(r * core::kBoundSafety, exact);
    }
  }
  EXPECT_GT(abandoned, 100);
  EXPECT_GT(finished, 100);
}

// ---------------------------------------------------------------------------------------------
// Lane blocks (screenDtwLanes()): 16 templates at once, each lane its own length, band and
// abandoning. Checked on every instruction set the machine has (the kernels follow
// useDtwInstructionSet()).

namespace {

// The instruction sets to compare; "best" is restored by the destructor.
struct EveryIsa {
  std::vector<std::string> names;
  EveryIsa() {
    for (const char* n : {"avx512", "avx2", "sse2", "portable"})
      if (core::useDtwInstructionSet(n)) names.push_back(n);
    core::useDtwInstructionSet("best");
  }
  ~EveryIsa() { core::useDtwInstructionSet("best"); }
};

struct LaneCase {
  int m = 0, dims = 0, count = 0;
  std::vector<double> query;                   // padded frames
  std::vector<std::vector<double>> templates;  // padded frames, one per lane
  std::vector<int> lengths;
  std::vector<core::DtwBand> bands;
  std::vector<double> exact;  // dtwDistance() per lane
};

// A block of `count` lanes against one query: random walks of one scale, a lane in four a near
// copy of the query (noise 1e-6 of the scale: where the screen's cancellation is worst) or an
// exact copy, the others independent walks, shifted in one case of three; lengths vary per lane.
LaneCase randomLanes(std::mt19937& rng, int trial) {
  std::uniform_int_distribution<int> len(2, 40);
  std::normal_distribution<double> g(0.0, 1.0);
  const double scales[] = {1e-3, 1.0, 1e3};
  const double scale = scales[trial % 3];
  LaneCase c;
  c.dims = trial % 2 ? 66 : (trial % 4 == 0 ? 21 : 7);
  c.count = trial % 5 == 0 ? 1 + trial % core::kScreenLanes : core::kScreenLanes;
  c.m = len(rng);
  const int stride = core::paddedStride(c.dims);
  auto walk = [&](int length) {
    std::vector<double> s(static_cast<std::size_t>(length) * stride, 0.0);
    for (int t = 0; t < length; ++t)
      for (int k = 0; k < c.dims; ++k)
        s[t * stride + k] = (t > 0 ? s[(t - 1) * stride + k] : 5.0 * scale) + scale * g(rng);
    return s;
  };
  c.query = walk(c.m);
  const double radius = trial % 7 ? 0.25 : 1.0;
  for (int l = 0; l < c.count; ++l) {
    std::vector<double> t;
    if (l % 4 == 1 || l % 8 == 3) {
      t = c.query;
      if (l % 4 == 1)
        for (int i = 0; i < c.m; ++i)
          for (int k = 0; k < c.dims; ++k) t[i * stride + k] += 1e-6 * scale * g(rng);
    } else {
      t = walk(len(rng));
      if (l % 3 == 2)
        for (int k = 0; k < c.dims; ++k) {
          const double shift = 3.0 * scale * g(rng);
          for (std::size_t j = 0; j < t.size() / stride; ++j) t[j * stride + k] += shift;
        }
    }
    c.lengths.push_back(static_cast<int>(t.size() / stride));
    c.templates.push_back(std::move(t));
  }
  core::DtwRows rows;
  for (int l = 0; l < c.count; ++l) {
    c.bands.push_back(core::sakoeChibaBand(c.m, c.lengths[l], radius));
    c.exact.push_back(
        core::dtwDistance(c.query.data(), c.templates[l].data(), stride, c.bands[l], &rows));
  }
  return c;
}

struct LaneForms {
  std::vector<float> values, norms, q, qn;
};

LaneForms laneForms(const LaneCase& c) {
  const int stride = core::paddedStride(c.dims);
  LaneForms f;
  std::vector<const double*> frames;
  for (const auto& t : c.templates) frames.push_back(t.data());
  core::screenLaneBlock(frames.data(), c.lengths.data(), c.count, stride, c.dims, &f.values,
                        &f.norms);
  core::screenRows(c.query.data(), c.m, stride, c.dims, &f.q, &f.qn);
  return f;
}

}  // namespace

TEST(DtwScreenLanes, BoundsTheExactDpOfEveryLaneAndIsTight) {
  const EveryIsa isas;
  ASSERT_FALSE(isas.names.empty());
  for (const std::string& isa : isas.names) {
    ASSERT_TRUE(core::useDtwInstructionSet(isa));
    std::mt19937 rng(47);
    int tight = 0, counted = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const LaneCase c = randomLanes(rng, trial);
      const LaneForms f = laneForms(c);
      // Every third lane skipped (nullptr) in one block of four.
      const core::DtwBand* bands[core::kScreenLanes] = {};
      double scale[core::kScreenLanes], out[core::kScreenLanes], at[core::kScreenLanes];
      for (int l = 0; l < core::kScreenLanes; ++l) scale[l] = 1.0;
      for (int l = 0; l < c.count; ++l)
        if (trial % 4 != 3 || l % 3 != 0) bands[l] = &c.bands[l];
      core::LaneBuffers buffers;
      const int finished =
          core::screenDtwLanes(f.q.data(), f.qn.data(), f.values.data(), f.norms.data(), c.dims,
                               bands, kInf, scale, &buffers, out, at);
      int expected = 0;
      for (int l = 0; l < core::kScreenLanes; ++l) {
        if (!bands[l]) {
          EXPECT_EQ(out[l], kInf);
          continue;
        }
        ++expected;
        ASSERT_LE(out[l] * core::kBoundSafety, c.exact[l])
            << isa << " trial " << trial << " lane " << l;
        ASSERT_GE(out[l], 0.0);
        if (c.exact[l] == 0.0) {
          EXPECT_EQ(out[l], 0.0);  // exact copies
        }
        if (l % 4 != 1 && l % 8 != 3) {  // not lost in the cancellation of a (near) copy
          ++counted;
          if (out[l] >= 0.999 * c.exact[l]) ++tight;
        }
      }
      EXPECT_EQ(finished, expected);
    }
    EXPECT_GE(tight, counted * 95 / 100) << isa;
  }
}

TEST(DtwScreenLanes, GivesUpOnlyOnLanesAboveTheLimit) {
  const EveryIsa isas;
  for (const std::string& isa : isas.names) {
    ASSERT_TRUE(core::useDtwInstructionSet(isa));
    std::mt19937 rng(53);
    std::uniform_real_distribution<double> frac(0.5, 1.5);
    int abandoned = 0, finished = 0, whole_blocks = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const LaneCase c = randomLanes(rng, trial);
      const LaneForms f = laneForms(c);
      const core::DtwBand* bands[core::kScreenLanes] = {};
      double scale[core::kScreenLanes], out[core::kScreenLanes], at[core::kScreenLanes];
      for (int l = 0; l < core::kScreenLanes; ++l) scale[l] = 1.0;
      for (int l = 0; l < c.count; ++l) {
        bands[l] = &c.bands[l];
        scale[l] = trial % 2 ? 1.0 : c.m + c.lengths[l];
      }
      // The limit: around lane 0's scaled distance (so that some lanes pass and some not); in
      // one trial of ten below every lane's (the block stops at its first row).
      const double best = trial % 10 == 9 ? -1.0 : c.exact[0] / scale[0] * frac(rng);
      core::LaneBuffers buffers;
      const int left =
          core::screenDtwLanes(f.q.data(), f.qn.data(), f.values.data(), f.norms.data(), c.dims,
                               bands, best, scale, &buffers, out, at);
      int live = 0;
      for (int l = 0; l < c.count; ++l) {
        if (out[l] == kInf) {
          ++abandoned;
          EXPECT_GT(c.exact[l], best * scale[l]) << isa << " trial " << trial << " lane " << l;
          EXPECT_LE(at[l] * core::kBoundSafety, c.exact[l]);
        } else {
          ++finished;
          ++live;
          EXPECT_LE(out[l] * core::kBoundSafety, c.exact[l]);
        }
      }
      EXPECT_EQ(left, live);
      if (live == 0) ++whole_blocks;
    }
    EXPECT_GT(abandoned, 300) << isa;
    EXPECT_GT(finished, 300) << isa;
    EXPECT_GE(whole_blocks, 20) << isa;  // the block stops once every lane has given up
  }
}

// ---------------------------------------------------------------------------------------------
// The embedding stage (dtw_embedding.h): distances of embedded frames, less both frames'
// rounding bounds, never exceed the frames' own; the lane screen and the lane LB_Keogh of
// embedded series, less their slack, never exceed the exact DTW; on frames near a subspace
// they come close to it.

namespace {

// Frames near a `rank`-dimensional subspace of `dims` (a random linear map of random walks, plus
// an offset and white jitter of `jitter`), at `scale`.
std::vector<double> lowRankSeries(std::mt19937& rng, const std::vector<double>& map, int rank,
                                  int dims, int length, double scale, double jitter) {
  std::normal_distribution<double> g(0.0, 1.0);
  const int stride = core::paddedStride(dims);
  std::vector<double> z(rank), s(static_cast<std::size_t>(length) * stride, 0.0);
  for (double& v : z) v = g(rng);
  const double offset = 3.0 * g(rng);
  for (int t = 0; t < length; ++t) {
    for (double& v : z) v += 0.3 * g(rng);
    for (int k = 0; k < dims; ++k) {
      double v = offset;
      for (int a = 0; a < rank; ++a) v += map[k * rank + a] * z[a];
      s[t * stride + k] = scale * (v + jitter * g(rng));
    }
  }
  return s;
}

core::DtwEmbedding embeddingOf(const std::vector<std::vector<double>>& series, int dims, int k) {
  const int stride = core::paddedStride(dims);
  std::vector<double> mean(dims, 0.0), cov(dims * dims, 0.0);
  int n = 0;
  for (const auto& s : series)
    for (std::size_t t = 0; t < s.size() / stride; ++t, ++n)
      for (int a = 0; a < dims; ++a) mean[a] += s[t * stride + a];
  for (double& v : mean) v /= n;
  for (const auto& s : series)
    for (std::size_t t = 0; t < s.size() / stride; ++t)
      for (int a = 0; a < dims; ++a)
        for (int b = 0; b < dims; ++b)
          cov[a * dims + b] += (s[t * stride + a] - mean[a]) * (s[t * stride + b] - mean[b]);
  return core::makeDtwEmbedding(cov, mean, dims, k);
}

}  // namespace

TEST(DtwEmbedding, EmbeddedDistancesBoundTheFramesDistances) {
  std::mt19937 rng(59);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int dims = trial % 2 ? 66 : 24, rank = 3 + trial % 6, k = 1 + trial % 9;
    const double scale = trial % 3 == 0 ? 1e-3 : (trial % 3 == 1 ? 1.0 : 1e4);
    std::vector<double> map(dims * rank);
    for (double& v : map) v = g(rng);
    const int stride = core::paddedStride(dims);
    std::vector<std::vector<double>> series;
    for (int s = 0; s < 6; ++s)
      series.push_back(lowRankSeries(rng, map, rank, dims, 20, scale, trial % 4 ? 0.01 : 1.0));
    series.push_back(series[0]);  // a copy, and a near copy (cancellation in the residual)
    for (double& v : series.back()) v += 1e-9 * scale * g(rng);
    const core::DtwEmbedding e = embeddingOf(series, dims, k);
    ASSERT_EQ(e.width(), k + 1);
    std::vector<std::vector<double>> embedded(series.size());
    std::vector<double> error(series.size());
    for (std::size_t s = 0; s < series.size(); ++s)
      error[s] = core::embedFrames(e, series[s].data(), 20, stride, &embedded[s]);
    for (std::size_t a = 0; a < series.size(); ++a)
      for (std::size_t b = 0; b < series.size(); ++b)
        for (int i = 0; i < 20; i += 3)
          for (int j = 0; j < 20; j += 4) {
            double d = 0.0;
            for (int c = 0; c < e.width(); ++c) {
              const double x = embedded[a][i * e.width() + c] - embedded[b][j * e.width() + c];
              d += x * x;
            }
            const double exact = core::frameDistance(series[a].data() + i * stride,
                                                     series[b].data() + j * stride, stride);
            ASSERT_LE(std::sqrt(d) - error[a] - error[b], exact)
                << "trial " << trial << " series " << a << ", " << b;
          }
  }
}

TEST(DtwEmbedding, LaneBoundsOfEmbeddedSeriesBoundTheExactDtwAndAreTight) {
  const EveryIsa isas;
  ASSERT_FALSE(isas.names.empty());
  std::normal_distribution<double> g(0.0, 1.0);
  for (const std::string& isa : isas.names) {
    ASSERT_TRUE(core::useDtwInstructionSet(isa));
    std::mt19937 rng(61);
    int tight = 0, counted = 0, keogh_positive = 0, suffix_gave_up = 0, rows_gave_up = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const int dims = 66, rank = 6, m = 12 + trial % 20, n = trial % 3 ? m : m + 3;
      const double scale = trial % 3 == 0 ? 1e-3 : (trial % 3 == 1 ? 1.0 : 1e3);
      std::vector<double> map(dims * rank);
      for (double& v : map) v = g(rng);
      const int stride = core::paddedStride(dims);
      std::vector<std::vector<double>> series;
      series.push_back(lowRankSeries(rng, map, rank, dims, m, scale, 0.01));  // the query
      for (int l = 0; l < core::kScreenLanes; ++l)
        series.push_back(l % 5 == 1 ? series[0]
                                    : lowRankSeries(rng, map, rank, dims, n, scale, 0.01));
      const core::DtwEmbedding e = embeddingOf(series, dims, 7);
      std::vector<std::vector<double>> embedded(series.size());
      std::vector<double> error(series.size()), norm(series.size(), 0.0);
      for (std::size_t s = 0; s < series.size(); ++s) {
        const int len = static_cast<int>(series[s].size() / stride);
        error[s] = core::embedFrames(e, series[s].data(), len, stride, &embedded[s]);
        for (int t = 0; t < len; ++t) {
          double v = 0.0;
          for (int c = 0; c < e.width(); ++c)
            v += embedded[s][t * e.width() + c] * embedded[s][t * e.width() + c];
          norm[s] = std::max(norm[s], std::sqrt(v));
        }
      }
      std::vector<const double*> frames;
      std::vector<int> lengths;
      std::vector<core::DtwBand> bands;
      std::vector<double> exact, slack(core::kScreenLanes), scales(core::kScreenLanes, 1.0);
      std::vector<float> margin(core::kScreenLanes);
      core::DtwRows rows;
      for (int l = 0; l < core::kScreenLanes; ++l) {
        const int len = static_cast<int>(series[l + 1].size() / stride);
        frames.push_back(embedded[l + 1].data());
        lengths.push_back(len);
        bands.push_back(core::sakoeChibaBand(m, len, 0.25));
        exact.push_back(
            core::dtwDistance(series[0].data(), series[l + 1].data(), stride, bands.back(), &rows));
        slack[l] = (m + len) * (error[0] + error[l + 1]);
        margin[l] = static_cast<float>(4.0 / (1 << 24) *
                                       (norm[l + 1] + 2.0 * std::sqrt(e.width()) * norm[0]));
      }
      std::vector<float> values, norms, q, qn;
      core::screenLaneBlock(frames.data(), lengths.data(), core::kScreenLanes, e.width(), e.width(),
                            &values, &norms);
      core::screenRows(embedded[0].data(), m, e.width(), e.width(), &q, &qn);
      const core::DtwBand* band_ptrs[core::kScreenLanes];
      for (int l = 0; l < core::kScreenLanes; ++l) band_ptrs[l] = &bands[l];
      double out[core::kScreenLanes], at[core::kScreenLanes];
      core::LaneBuffers buffers;
      core::screenDtwLanes(q.data(), qn.data(), values.data(), norms.data(), e.width(), band_ptrs,
                           kInf, scales.data(), &buffers, out, at, nullptr, 0, slack.data());
      for (int l = 0; l < core::kScreenLanes; ++l) {
        ASSERT_LE(out[l] * core::kBoundSafety, exact[l]) << isa << " trial " << trial;
        if (exact[l] > 0.0) {
          ++counted;
          if (out[l] >= 0.8 * exact[l]) ++tight;
        }
      }
      if (n != m) continue;  // LB_Keogh: the lanes of one length (one band)
      // The query's envelope per column of the (shared) band, from the embedded query rows.
      const int w = e.width();
      std::vector<double> lo(n * w, kInf), hi(n * w, -kInf);
      for (int i = 0; i < m; ++i)
        for (int j = bands[0].lo[i]; j <= bands[0].hi[i]; ++j)
          for (int c = 0; c < w; ++c) {
            lo[j * w + c] = std::min(lo[j * w + c], embedded[0][i * w + c]);
            hi[j * w + c] = std::max(hi[j * w + c], embedded[0][i * w + c]);
          }
      std::vector<float> envelope(n * 2 * w);
      for (int j = 0; j < n; ++j)
        for (int c = 0; c < w; ++c) {
          envelope[j * 2 * w + c] = static_cast<float>(lo[j * w + c]);
          envelope[j * 2 * w + w + c] = static_cast<float>(hi[j * w + c]);
        }
      double keogh[core::kScreenLanes];
      std::vector<float> terms(static_cast<std::size_t>(n) * core::kScreenLanes, -1.0f);
      core::screenKeoghLanes(envelope.data(), values.data(), w, n, margin.data(), keogh,
                             terms.data());
      for (int l = 0; l < core::kScreenLanes; ++l) {
        ASSERT_LE((keogh[l] - slack[l]) * core::kBoundSafety, exact[l])
            << isa << " trial " << trial << " lane " << l;
        if (keogh[l] - slack[l] > 0.0) ++keogh_positive;
      }
      // The suffix sums of the column terms (screenDtwLanes()'s suffix): with them the lanes
      // give up only where the exact DTW is above the limit, earlier than on row minima.
      std::vector<float> suffix(static_cast<std::size_t>(values.size() / w + 1), 0.0f);
      for (int j = n - 1; j >= 0; --j)
        for (int l = 0; l < core::kScreenLanes; ++l) {
          const float term = terms[static_cast<std::size_t>(j) * core::kScreenLanes + l];
          ASSERT_GE(term, 0.0f);
          suffix[static_cast<std::size_t>(j) * core::kScreenLanes + l] =
              suffix[static_cast<std::size_t>(j + 1) * core::kScreenLanes + l] + term;
        }
      std::vector<double> sorted(exact);
      std::sort(sorted.begin(), sorted.end());
      const double limit = sorted[core::kScreenLanes / 2];  // about half the lanes above it
      double with[core::kScreenLanes], without[core::kScreenLanes], at_with[core::kScreenLanes];
      core::screenDtwLanes(q.data(), qn.data(), values.data(), norms.data(), w, band_ptrs, limit,
                           scales.data(), &buffers, without, at, nullptr, 0, slack.data());
      core::screenDtwLanes(q.data(), qn.data(), values.data(), norms.data(), w, band_ptrs, limit,
                           scales.data(), &buffers, with, at_with, nullptr, 0, slack.data(),
                           suffix.data());
      for (int l = 0; l < core::kScreenLanes; ++l) {
        if (with[l] == kInf) {
          ++suffix_gave_up;
          EXPECT_GT(exact[l], limit) << isa << " trial " << trial << " lane " << l;
          EXPECT_LE(at_with[l] * core::kBoundSafety, exact[l]) << isa << " trial " << trial;
        } else {
          EXPECT_LE(with[l] * core::kBoundSafety, exact[l]) << isa << " trial " << trial;
          EXPECT_NE(without[l], kInf) << "gave up on row minima, not with the suffix";
        }
        if (without[l] == kInf) ++rows_gave_up;
      }
    }
    // On frames near a 6-dimensional subspace, 7 directions see nearly all of the distance.
    EXPECT_GE(tight, counted * 9 / 10) << isa;
    EXPECT_GT(keogh_positive, 100) << isa;
    EXPECT_GE(suffix_gave_up, rows_gave_up) << isa;
    EXPECT_GT(suffix_gave_up, 0) << isa;
  }
}

// screenMoveLanes(): a copy of the chosen lanes, on every instruction set.
TEST(DtwScreenLanes, MovesTheChosenLanesExactly) {
  const EveryIsa isas;
  for (const std::string& isa : isas.names) {
    ASSERT_TRUE(core::useDtwInstructionSet(isa));
    std::mt19937 rng(71);
    std::uniform_real_distribution<float> value(-1e3f, 1e3f);
    std::uniform_int_distribution<int> lane(-1, core::kScreenLanes - 1);
    for (int trial = 0; trial < 50; ++trial) {
      const std::size_t vectors = 1 + trial % 13;
      std::vector<float> src(vectors * core::kScreenLanes), dst(src.size());
      for (float& v : src) v = value(rng);
      for (float& v : dst) v = value(rng);
      int from[core::kScreenLanes];
      for (int& f : from) f = trial == 0 ? -1 : lane(rng);
      const std::vector<float> before = dst;
      core::screenMoveLanes(src.data(), dst.data(), vectors, from);
      for (std::size_t v = 0; v < vectors; ++v)
        for (int l = 0; l < core::kScreenLanes; ++l) {
          const float expected = from[l] < 0 ? before[v * core::kScreenLanes + l]
                                             : src[v * core::kScreenLanes + from[l]];
          ASSERT_EQ(dst[v * core::kScreenLanes + l], expected)
              << isa << " trial " << trial << " vector " << v << " lane " << l;
        }
    }
  }
}
