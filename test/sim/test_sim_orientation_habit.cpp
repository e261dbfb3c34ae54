// The "orientation_habits" real-recording effect (issue 10 item 6; docs/simulator.md): each
// signer turns the hand their own way, recordings jitter about it, some recordings have the
// palm turned away; the handshape and everything else stay as they were, the plain sets and the
// robot are untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sign_hand/features/flexion_angle_feature.h"
#include "sign_hand/sim/placement.h"
#include "sign_hand/sim/static_dataset.h"
#include "sign_hand/sim/subject.h"
#include "test_human_hand.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kReference = 0.184;  // hand length the scale is taken against, m

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

const HandModel& model() { return sign_hand::test::humanHand(); }

SubjectVariation withHabits() {
  SubjectVariation v;
  v.orientation_habits = true;
  return v;
}

}  // namespace

TEST(SimOrientationHabit, IsOneMoreEffectInAllAndOffInThePlainSets) {
  StaticDatasetConfig plain;
  EXPECT_FALSE(plain.variation.orientation_habits);
  StaticDatasetConfig one;
  enableRealEffects(one, {"orientation_habits"});
  EXPECT_TRUE(one.variation.orientation_habits);
  EXPECT_EQ(realEffectsName(one), "orientation_habits");
  StaticDatasetConfig all;
  enableRealEffects(all, {"all"});
  EXPECT_EQ(realEffectsName(all),
            "hand_type_flips,short_recordings,occlusion_guesses,posture_styles,orientation_habits");
  // Without the effect no subject has a habit: the plain placement is the thesis' hand.
  for (int i = 0; i < 20; ++i)
    EXPECT_FALSE(makeHumanSubject(i, 1, kReference).placement.hasOrientationHabit()) << i;
}

TEST(SimOrientationHabit, EachSignerHasTheirOwnTurnWithinItsLimits) {
  const SubjectVariation v = withHabits();
  int palm_away_signers = 0;
  double largest = 0.0;
  for (int i = 0; i < 60; ++i) {
    const SubjectParams s = makeHumanSubject(i, 1, kReference, v);
    const PlacementHabit& h = s.placement;
    ASSERT_TRUE(h.hasOrientationHabit());
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::fabs(h.orientation_offset_rad[k]), 2.5 * v.orientation_offset_sd_rad);
      largest = std::max(largest, std::fabs(h.orientation_offset_rad[k]));
    }
    EXPECT_DOUBLE_EQ(h.orientation_jitter_sd_rad, v.orientation_jitter_sd_rad);
    EXPECT_GE(std::fabs(h.palm_away_roll_rad), v.palm_away_roll_min_rad);
    EXPECT_LE(std::fabs(h.palm_away_roll_rad), v.palm_away_roll_max_rad);
    if (h.palm_away_probability == v.palm_away_recording_probability) ++palm_away_signers;
    // Reproducible from (seed, index).
    EXPECT_EQ(makeHumanSubject(i, 1, kReference, v).placement.orientation_offset_rad,
              h.orientation_offset_rad);
  }
  EXPECT_GT(largest, 15.0 * kDeg);  // signers differ by far more than the plain 3.4 deg tilt
  EXPECT_GE(palm_away_signers, 4);  // about one in five of 60
  EXPECT_LE(palm_away_signers, 24);
}

TEST(SimOrientationHabit, LeavesTheRestOfTheSubjectAsItWas) {
  // The habit has its own random stream: the hand, the style and the distance do not move.
  const SubjectParams with = makeHumanSubject(7, 1, kReference, withHabits());
  const SubjectParams without = makeHumanSubject(7, 1, kReference);
  EXPECT_EQ(with.side, without.side);
  EXPECT_EQ(with.shape.scale, without.shape.scale);
  EXPECT_EQ(with.style.curl_gain, without.style.curl_gain);
  EXPECT_EQ(with.placement.distance_m, without.placement.distance_m);
  EXPECT_FALSE(with.placement.orientation_offset_rad.isZero());
}

TEST(SimOrientationHabit, TurnsTheHandByTheSignersOffsetAndSometimesThePalmAway) {
  SubjectParams s = makeHumanSubject(3, 1, kReference, withHabits());
  s.side = HandSide::kRight;
  s.placement.orientation_offset_rad = Vec3(0.0, 0.0, 20.0 * kDeg);  // roll only
  s.placement.orientation_jitter_sd_rad = 0.0;
  s.placement.palm_away_probability = 0.0;
  for (const std::string& position : positionNames()) {
    const HandPlacement nominal = nominalPlacement(position, 0.35, 0.0, s.side);
    Rng rng(5);
    double added = 0.0;
    const HandPlacement turned = withOrientationHabit(nominal, s, rng, &added);
    // The same turn in the hand's frame at every position.
    EXPECT_NEAR(angle(turned.palmNormal(), nominal.palmNormal()), 20.0 * kDeg, 1e-9) << position;
    EXPECT_NEAR(angle(turned.handDirection(), nominal.handDirection()), 0.0, 1e-9);  // a roll
    EXPECT_EQ(turned.palm_position, nominal.palm_position);
    EXPECT_DOUBLE_EQ(added, 20.0 * kDeg);
  }
  // A yaw turns the fingers in the palm's plane: the normal stays.
  s.placement.orientation_offset_rad = Vec3(15.0 * kDeg, 0.0, 0.0);
  const HandPlacement centre = nominalPlacement("centre", 0.35, 0.0, s.side);
  Rng rng(6);
  const HandPlacement yawed = withOrientationHabit(centre, s, rng);
  EXPECT_NEAR(angle(yawed.handDirection(), centre.handDirection()), 15.0 * kDeg, 1e-9);
  EXPECT_NEAR(angle(yawed.palmNormal(), centre.palmNormal()), 0.0, 1e-9);

  // Palm turned away: the normal points away from the device (+y from a palm above it).
  s.placement.orientation_offset_rad.setZero();
  s.placement.palm_away_probability = 1.0;
  s.placement.palm_away_roll_rad = 150.0 * kDeg;
  const HandPlacement away = withOrientationHabit(centre, s, rng);
  EXPECT_GT(away.palmNormal().y(), 0.8);
  EXPECT_LT(centre.palmNormal().y(), -0.99);
}

TEST(SimOrientationHabit, TheRobotsPlacementIsUnchangedAndNothingIsDrawn) {
  const SubjectParams robot = makeRobotSubject(2, 1, kReference);
  EXPECT_FALSE(robot.placement.hasOrientationHabit());
  const HandPlacement nominal = nominalPlacement("centre", 0.35, 0.3, robot.side);
  Rng rng(9);
  Rng before = rng;
  double added = 1.0;
  const HandPlacement out = withOrientationHabit(nominal, robot, rng, &added);
  EXPECT_EQ(out.orientation, nominal.orientation);
  EXPECT_EQ(added, 0.0);
  EXPECT_EQ(before.bits(), rng.bits());  // the two streams are still in step
}

// In a generated set (no tracking noise, so frame compares to frame): the effect moves the
// palm normal and the hand direction by each signer's own turn, the same every recording
// up to the jitter, and leaves the palm position and the handshape (palm-frame joint angles)
// exactly where they were.
TEST(SimOrientationHabit, InADatasetItTurnsTheHandAndKeepsTheHandshape) {
  StaticDatasetConfig c;
  c.subjects = 6;
  c.labels = {"1", "A", "L"};
  c.frames_per_position = 3;
  c.tracking.enabled = false;
  const auto plain = generateStaticDataset(model(), c);
  enableRealEffects(c, {"orientation_habits"});
  const auto turned = generateStaticDataset(model(), c);
  ASSERT_EQ(plain.size(), turned.size());
  const FlexionAngleFeature angles;
  std::map<std::string, double> mean_turn;
  std::map<std::string, int> n;
  std::map<std::string, double> max_turn;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const HandFrame& p = plain[i].frame;
    const HandFrame& t = turned[i].frame;
    ASSERT_EQ(plain[i].subject, turned[i].subject);
    if (!p.valid || !t.valid) continue;
    EXPECT_LT((p.palm_position - t.palm_position).norm(), 1e-9);
    const auto ap = angles.compute(p), at = angles.compute(t);
    for (int k = 0; k < FlexionAngleFeature::kDimension; ++k)
      EXPECT_NEAR(ap[k], at[k], 1e-6) << "handshape value " << k;
    const double a =
        angle(p.palm_normal, t.palm_normal) + angle(p.hand_direction, t.hand_direction);
    mean_turn[plain[i].subject] += a;
    ++n[plain[i].subject];
    max_turn[plain[i].subject] = std::max(max_turn[plain[i].subject], a);
  }
  ASSERT_EQ(mean_turn.size(), 6u);
  int turned_signers = 0;
  for (auto& [subject, sum] : mean_turn) {
    const double mean = sum / n[subject];
    EXPECT_GT(max_turn[subject], 1.0 * kDeg) << subject;  // everyone's hand turned somewhat
    if (mean > 10.0 * kDeg) ++turned_signers;
  }
  EXPECT_GE(turned_signers, 3);  // most signers hold it visibly their own way
}
