// The thesis' 9-D posture feature (4.3, eq. 1-2) against distances worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sign_hand/features/posture_feature.h"

using namespace sign_hand::core;

namespace {

// Fingertips placed on Pythagorean triples (in cm) around the palm, so every distance is a
// whole number of centimetres:
//   palm -> thumb (3,4,0) = 5, index (3,4,-12) = 13, middle (0,0,-12) = 12,
//           ring (0,5,-12) = 13, pinky (0,9,-12) = 15;
//   thumb-index (0,0,12) = 12, index-middle (3,4,0) = 5, middle-ring (0,5,0) = 5,
//   ring-pinky (0,4,0) = 4.
HandFrame knownHand(const Vec3& palm) {
  HandFrame f;
  f.valid = true;
  f.palm_position = palm;
  f.palm_normal = Vec3(0, -1, 0);
  f.hand_direction = Vec3(0, 0, -1);
  const double cm = 0.01;
  const Vec3 tips[kFingerCount] = {{3, 4, 0}, {3, 4, -12}, {0, 0, -12}, {0, 5, -12}, {0, 9, -12}};
  for (int i = 0; i < kFingerCount; ++i) {
    f.fingers[i].tip_position = palm + tips[i] * cm;
    f.fingers[i].direction = Vec3(0, 0, -1);
  }
  return f;
}

// The vector-returning compute() of the base class (the derived override hides it).
std::vector<double> thesisFeature(const HandFrame& f) {
  const ThesisDistanceFeature feature;
  return static_cast<const PostureFeature&>(feature).compute(f);
}

const double kExpected[9] = {0.05, 0.13, 0.12, 0.13, 0.15, 0.12, 0.05, 0.05, 0.04};

}  // namespace

TEST(ThesisDistanceFeature, MatchesHandComputedDistances) {
  const ThesisDistanceFeature feature;
  EXPECT_EQ(feature.name(), "thesis_distances_9d");
  ASSERT_EQ(feature.dimension(), 9);
  const std::vector<double> v = thesisFeature(knownHand(Vec3(0, 0, 0)));
  ASSERT_EQ(v.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(v[i], kExpected[i], 1e-15) << "component " << i;
}

TEST(ThesisDistanceFeature, InvariantToWhereTheHandIs) {
  const ThesisDistanceFeature feature;
  double out[9];
  feature.compute(knownHand(Vec3(0.08, 0.31, -0.05)), out);  // 31 cm above the device, off-centre
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(out[i], kExpected[i], 1e-12) << "component " << i;
}

TEST(ThesisDistanceFeature, UsesOnlyPalmAndFingertipPositions) {
  const ThesisDistanceFeature feature;
  HandFrame f = knownHand(Vec3(0, 0.2, 0));
  const std::vector<double> before = thesisFeature(f);
  f.palm_velocity = Vec3(0.5, 0, 0);
  f.palm_normal = Vec3(1, 0, 0);
  for (Finger& fi : f.fingers) {
    fi.direction = Vec3(0, 1, 0);
    fi.tip_velocity = Vec3(0, 0, 1);
    fi.is_extended = !fi.is_extended;
    for (Vec3& j : fi.joints) j = Vec3(1, 2, 3);
  }
  EXPECT_EQ(thesisFeature(f), before);
}

TEST(ThesisDistanceFeature, ThumbMovingChangesOnlyItsDistances) {
  const ThesisDistanceFeature feature;
  HandFrame f = knownHand(Vec3(0, 0, 0));
  f.fingers[0].tip_position = Vec3(0.06, 0.08, 0);  // palm-thumb 10 cm, thumb-index (3,4,12) cm
  const std::vector<double> v = thesisFeature(f);
  EXPECT_NEAR(v[0], 0.10, 1e-15);
  EXPECT_NEAR(v[5], 0.13, 1e-15);
  for (int i : {1, 2, 3, 4, 6, 7, 8}) EXPECT_NEAR(v[i], kExpected[i], 1e-15) << "component " << i;
}

TEST(PostureFeatureFactory, KnownAndUnknownNames) {
  const std::vector<std::string> names = postureFeatureNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "thesis_distances_9d"), names.end());
  for (const std::string& n : names) EXPECT_EQ(makePostureFeature(n)->name(), n);
  try {
    makePostureFeature("distances_10d");
    FAIL() << "an unknown feature name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thesis_distances_9d"), std::string::npos)
        << "lists the known names";
  }
}
