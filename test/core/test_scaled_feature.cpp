#include <gtest/gtest.h>

#include "sign_hand/features/posture_feature.h"

using namespace sign_hand::core;

namespace {

// A hand whose middle finger's bones are 0.05, 0.04, 0.03, 0.02 m long (size 0.14 m) and whose
// fingertips sit at known places, scaled by `scale`.
HandFrame hand(double scale) {
  HandFrame f;
  f.valid = true;
  f.palm_position = Vec3(0, 0.3, 0) * scale;
  for (int i = 0; i < kFingerCount; ++i) {
    f.fingers[i].tip_position = Vec3(0.02 * i, 0.3, -0.08) * scale;
    double z = 0;
    const double bones[4] = {0.05, 0.04, 0.03, 0.02};
    f.fingers[i].joints[0] = Vec3(0.02 * i, 0.3, 0) * scale;
    for (int b = 0; b < 4; ++b) {
      z -= bones[b];
      f.fingers[i].joints[b + 1] = Vec3(0.02 * i, 0.3, z) * scale;
    }
  }
  return f;
}

}  // namespace

TEST(ScaledDistanceFeature, IsTheThesisFeatureOverTheMiddleFingersLength) {
  const HandFrame f = hand(1.0);
  EXPECT_NEAR(ScaledDistanceFeature::handSize(f), 0.14, 1e-12);
  double thesis[9], scaled[9];
  ThesisDistanceFeature().compute(f, thesis);
  ScaledDistanceFeature().compute(f, scaled);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(scaled[i], thesis[i] / 0.14, 1e-12) << i;
}

TEST(ScaledDistanceFeature, DoesNotChangeWithHandSize) {
  double small[9], large[9];
  ScaledDistanceFeature().compute(hand(0.8), small);
  ScaledDistanceFeature().compute(hand(1.25), large);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(small[i], large[i], 1e-12) << i;
  double thesis_small[9], thesis_large[9];
  ThesisDistanceFeature().compute(hand(0.8), thesis_small);
  ThesisDistanceFeature().compute(hand(1.25), thesis_large);
  EXPECT_GT(thesis_large[0] - thesis_small[0], 0.01);  // the thesis feature grows with the hand
}

TEST(PostureFeatureFactory, KnowsBothFeaturesAndNamesThemOnError) {
  EXPECT_EQ(makePostureFeature("thesis_distances_9d")->dimension(), 9);
  EXPECT_EQ(makePostureFeature("scaled_distances_9d")->name(), "scaled_distances_9d");
  try {
    makePostureFeature("nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scaled_distances_9d"), std::string::npos);
  }
}
