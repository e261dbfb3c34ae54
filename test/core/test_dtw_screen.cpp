// The single-precision screen of the large DTW search (dtw_screen.h): a lower bound of the
// exact double DP in floating point, for near-identical series (where |q|^2 + |t|^2 - 2 q.t
// cancels), large and small magnitudes and shifted series; tight enough to be worth it; and it
// gives up only on series that really exceed the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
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
