// Trajectory interpolation: exact at keyframes, monotone and inside the range between two of
// them, held before the first and after the last; the minimum-jerk blend itself.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sign_hand/actuate/trajectory.h"

using namespace sign_hand::actuate;

namespace {

// grab as in config/trajectories.yaml: 5 -> A (held) -> 5.
Trajectory grab() {
  Trajectory t;
  t.keyframes = {{0.0, {1, 1, 1, 1, 1}},
                 {0.9, {0, 0, 0, 0, 0}},
                 {1.3, {0, 0, 0, 0, 0}},
                 {2.4, {1, 1, 1, 1, 1}}};
  return t;
}

}  // namespace

TEST(MinimumJerk, EndpointsMidpointAndClamping) {
  EXPECT_EQ(minimumJerk(0.0), 0.0);
  EXPECT_EQ(minimumJerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(minimumJerk(0.5), 0.5);  // symmetric about the middle
  EXPECT_EQ(minimumJerk(-0.5), 0.0);
  EXPECT_EQ(minimumJerk(1.5), 1.0);
  double previous = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    const double v = minimumJerk(i / 1000.0);
    EXPECT_GE(v, previous) << "at s = " << i / 1000.0;
    previous = v;
  }
}

TEST(Trajectory, ExactAtEveryKeyframe) {
  const Trajectory t = grab();
  for (const Keyframe& k : t.keyframes) EXPECT_EQ(t.sample(k.time), k.targets) << k.time;
  // Awkward values: a + (b - a) * 1 need not equal b in floating point; sample() must.
  Trajectory odd;
  odd.keyframes = {{0.0, {0.1}}, {0.3, {0.7}}, {0.7, {0.3}}};
  EXPECT_EQ(odd.sample(0.3), std::vector<double>{0.7});
  EXPECT_EQ(odd.sample(0.7), std::vector<double>{0.3});
  EXPECT_DOUBLE_EQ(odd.duration(), 0.7);
}

TEST(Trajectory, MonotoneAndInsideTheRangeBetweenTwoKeyframes) {
  const Trajectory t = grab();
  std::vector<double> previous = t.sample(0.0);
  for (int i = 1; i <= 900; ++i) {  // closing: 0 .. 0.9 s
    const std::vector<double> v = t.sample(i * 0.001);
    for (std::size_t j = 0; j < v.size(); ++j) {
      EXPECT_LE(v[j], previous[j]) << "t = " << i * 0.001 << " joint " << j;
      EXPECT_GE(v[j], 0.0);
      EXPECT_LE(v[j], 1.0);
    }
    previous = v;
  }
  for (int i = 1301; i <= 2400; ++i) {  // opening: 1.3 .. 2.4 s
    const std::vector<double> v = t.sample(i * 0.001);
    for (std::size_t j = 0; j < v.size(); ++j) EXPECT_GE(v[j], previous[j]) << i * 0.001;
    previous = v;
  }
  // Halfway in time is halfway in value (the blend is symmetric), strictly between the ends.
  EXPECT_NEAR(t.sample(0.45)[0], 0.5, 1e-12);
  EXPECT_GT(t.sample(0.2)[0], 0.5);
  EXPECT_LT(t.sample(0.2)[0], 1.0);
}

TEST(Trajectory, HoldsBetweenEqualKeyframesAndOutsideItsTimes) {
  const Trajectory t = grab();
  EXPECT_EQ(t.sample(1.1), (std::vector<double>{0, 0, 0, 0, 0}));
  EXPECT_EQ(t.sample(-1.0), (std::vector<double>{1, 1, 1, 1, 1}));
  EXPECT_EQ(t.sample(10.0), (std::vector<double>{1, 1, 1, 1, 1}));
  EXPECT_EQ(t.sample(std::nan("")), (std::vector<double>{1, 1, 1, 1, 1}));
  EXPECT_TRUE(Trajectory{}.sample(0.5).empty());
}

TEST(Trajectory, JointsMoveIndependently) {
  // The wrist path of the rotation gestures, and a hand keyframe pair where only some joints
  // change: unchanged joints stay exactly where they are.
  Trajectory hand;
  hand.keyframes = {{0.0, {1, 1, 1, 1, 1}}, {0.8, {1, 0.5, 1, 1, 1}}};
  const std::vector<double> mid = hand.sample(0.4);
  EXPECT_EQ(mid[0], 1.0);
  EXPECT_NEAR(mid[1], 0.75, 1e-12);
  EXPECT_EQ(mid[4], 1.0);
}
