// The simulator's random numbers and smooth noise: reproducible, and with the statistics the
// tracking parameters assume.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sign_hand/sim/random.h"
#include "sign_hand/sim/smooth_noise.h"

using namespace sign_hand::sim;

TEST(SimRandom, SameSeedSameNumbersAndNamedStreamsAreIndependent) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.bits();
    EXPECT_EQ(x, b.bits());
    EXPECT_NE(x, c.bits());
  }
  // A stream's numbers depend on its name and index only, not on other streams' use.
  Rng s1 = Rng::derive(7, "subject", 3);
  Rng other = Rng::derive(7, "noise", 3);
  for (int i = 0; i < 10; ++i) other.bits();
  Rng s2 = Rng::derive(7, "subject", 3);
  EXPECT_EQ(s1.bits(), s2.bits());
  EXPECT_NE(Rng::derive(7, "subject", 3).bits(), Rng::derive(7, "subject", 4).bits());
}

TEST(SimRandom, DistributionsHaveTheirMoments) {
  Rng r(1);
  const int n = 200000;
  double sum = 0.0, sq = 0.0, u_sum = 0.0;
  int hits = 0, geo = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sq += x * x;
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    u_sum += u;
    hits += r.chance(0.25);
    geo += r.geometric(8.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sq / n), 1.0, 0.01);
  EXPECT_NEAR(u_sum / n, 0.5, 0.01);
  EXPECT_NEAR(hits / static_cast<double>(n), 0.25, 0.01);
  EXPECT_NEAR(geo / static_cast<double>(n), 8.0, 0.1);
  for (int i = 0; i < 1000; ++i) {
    const int k = r.uniformInt(-2, 3);
    EXPECT_GE(k, -2);
    EXPECT_LE(k, 3);
    EXPECT_LE(std::abs(r.clampedNormal(1.0, 5.0, 0.5) - 1.0), 0.5);
  }
}

TEST(SimSmoothNoise, UnitVarianceAndASmallDerivative) {
  Rng r(3);
  const double dt = 1.0 / 120.0, tau = 0.5;
  SmoothNoise noise(tau, dt, r);
  const int n = 400000;
  double sq = 0.0, dsq = 0.0, last = noise.value();
  for (int i = 0; i < n; ++i) {
    const double x = noise.next(r);
    sq += x * x;
    dsq += (x - last) * (x - last);
    last = x;
  }
  EXPECT_NEAR(std::sqrt(sq / n), 1.0, 0.08);
  // Smooth, not white: successive values barely differ (white noise would give sqrt(2)).
  EXPECT_LT(std::sqrt(dsq / n), 0.05);
}
