// Simulated mid-air writing: 26 letters, a person's place and size kept across seeds, the
// samples moving within the Leap's reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sign_hand/sim/air_writing.h"

using namespace sign_hand::sim;

namespace {

// The mean of every frame of person p's samples (x, y, z).
std::vector<double> meanPosition(const sign_hand::core::GestureDataset& d,
                                 const std::vector<std::string>& who, const std::string& p) {
  std::vector<double> m(3, 0.0);
  double n = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (who[i] != p) continue;
    for (int t = 0; t < d.samples[i].length(); ++t, ++n)
      for (int k = 0; k < 3; ++k) m[k] += d.samples[i].frame(t)[k];
  }
  for (double& v : m) v /= n;
  return m;
}

}  // namespace

TEST(SimAirWriting, EveryLetterEveryPersonWithinReach) {
  AirWritingOptions o;
  o.subjects = 3;
  o.samples_per_subject = 2;
  std::vector<std::string> who;
  const auto d = makeAirWriting(o, &who);
  ASSERT_EQ(d.class_names.size(), 26u);
  EXPECT_EQ(d.class_names.front(), "A");
  EXPECT_EQ(d.dimension, 3);
  ASSERT_EQ(d.size(), 3u * 2u * 26u);
  ASSERT_EQ(who.size(), d.size());
  EXPECT_EQ(std::set<std::string>(who.begin(), who.end()),
            (std::set<std::string>{"p0", "p1", "p2"}));
  for (const auto& s : d.samples) {
    EXPECT_GE(s.length(), 40);  // >= 0.8 s x 54 Hz, less the warp
    ASSERT_TRUE(s.finite());
    for (int t = 0; t < s.length(); ++t) {
      EXPECT_LT(std::abs(s.frame(t)[0]), 250.0);  // mm: over the device, within its field
      EXPECT_GT(s.frame(t)[1], 60.0);
      EXPECT_LT(s.frame(t)[1], 450.0);
    }
  }
  for (int c = 0; c < 26; ++c) EXPECT_EQ(d.classCounts()[c], 6);
}

TEST(SimAirWriting, APersonWritesInTheSamePlaceInEverySeedAndDifferentlyFromOthers) {
  AirWritingOptions a;
  a.subjects = 2;
  a.samples_per_subject = 1;
  AirWritingOptions b = a;
  b.seed = 99;
  std::vector<std::string> wa, wb;
  const auto da = makeAirWriting(a, &wa);
  const auto db = makeAirWriting(b, &wb);
  EXPECT_NE(da.samples[0].data, db.samples[0].data);  // the seed varies the samples ...
  const auto pa = meanPosition(da, wa, "p0"), pb = meanPosition(db, wb, "p0");
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(pa[k], pb[k], 15.0) << k;  // ... not the person
  const auto other = meanPosition(da, wa, "p1");
  double apart = 0.0;
  for (int k = 0; k < 3; ++k) apart += (pa[k] - other[k]) * (pa[k] - other[k]);
  EXPECT_GT(std::sqrt(apart), 15.0);
  EXPECT_EQ(makeAirWriting(a).samples[5].data, da.samples[5].data);  // deterministic
  AirWritingOptions bad;
  bad.subjects = 0;
  EXPECT_THROW(makeAirWriting(bad), std::invalid_argument);
}
