// The single-precision screen of the large DTW search (dtw_screen.h): a lower bound of the
// exact double DP in floating point, for near-identical series (where |q|^2 + |t|^2 - 2 q.t
// cancels), large and small magnitudes and shifted series; tight enough to be worth it; and it
// gives up only on series that really exceed the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sign_hand/dynamic/dtw_distance.h"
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
