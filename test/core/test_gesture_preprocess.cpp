// The 21-D gesture feature and the pre-processing rules of thesis 5.2, each on its own.
#include <gtest/gtest.h>

#include <cmath>

#include "sign_hand/dynamic/gesture_feature.h"
#include "sign_hand/dynamic/gesture_preprocess.h"

namespace core = sign_hand::core;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A usable frame: the hand up (-z), palm to the camera (-y), finger f bent by `bend` rad.
core::HandFrame handFrame(double bend, std::int64_t id = 1) {
  core::HandFrame f;
  f.frame_id = id;
  f.stamp = 0.2 * id;
  f.valid = true;
  f.hands_in_view = 1;
  f.confidence = 1.0;
  f.palm_position = core::Vec3(0.0, 0.2, 0.0);
  f.palm_normal = core::Vec3(0.0, -1.0, 0.0);
  f.hand_direction = core::Vec3(0.0, 0.0, -1.0);
  for (int i = 0; i < core::kFingerCount; ++i) {
    core::Finger& fi = f.fingers[i];
    const double a = bend * (i + 1) / 5.0;
    fi.direction = core::Vec3(0.0, -std::sin(a), -std::cos(a));
    fi.tip_position = core::Vec3(0.01 * i, 0.2, -0.08);
    for (int j = 0; j < core::kJointCount; ++j) fi.joints[j] = core::Vec3(0.01 * i, 0.2, -0.02 * j);
  }
  return f;
}

core::RawGesture rawOf(const std::vector<double>& values, int dims,
                       const std::vector<bool>& usable) {
  core::RawGesture g;
  g.features.dims = dims;
  g.features.data = values;
  for (bool u : usable)
    g.defects.push_back(u ? core::FrameDefect::kNone : core::FrameDefect::kNotValid);
  return g;
}

// n frames of a 2-D series: `still_front` + 1 equal frames, a ramp, `still_back` + 1 equal
// frames; `jitter` (relative to the ramp step) in the still parts.
core::TimeSeries rampWithStillEnds(int n, int still_front, int still_back, double jitter = 0.0) {
  core::TimeSeries s(n, 2);
  const int ramp_end = n - 1 - still_back;
  for (int t = 0; t < n; ++t) {
    const int pos = std::clamp(t, still_front, ramp_end) - still_front;
    const bool still = t <= still_front || t >= ramp_end;
    const double j = still ? jitter * ((t % 2) ? 1.0 : -1.0) : 0.0;
    s.frame(t)[0] = pos + j;
    s.frame(t)[1] = -2.0 * pos + j;
  }
  return s;
}

}  // namespace

TEST(GestureFeature, DirectionsNormalAndHandDirectionInThesisOrder) {
  const core::HandFrame f = handFrame(0.5);
  double v[core::kGestureFeatureDimension];
  core::gestureFeature(f, v);
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v[3 * i + k], f.fingers[i].direction[k]);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(v[core::kPalmNormalOffset + k], f.palm_normal[k]);
    EXPECT_EQ(v[core::kHandDirectionOffset + k], f.hand_direction[k]);
  }
}

TEST(GestureFeature, RawGestureMarksUnusableFrames) {
  std::vector<core::HandFrame> frames = {handFrame(0.1, 1), handFrame(0.2, 2), handFrame(0.3, 3)};
  frames[1].valid = false;
  frames[2].fingers[3].direction = core::Vec3::Zero();
  const core::RawGesture g = core::rawGestureFromFrames(frames);
  ASSERT_EQ(g.length(), 3);
  EXPECT_TRUE(g.usable(0));
  EXPECT_EQ(g.defects[1], core::FrameDefect::kNotValid);
  EXPECT_EQ(g.defects[2], core::FrameDefect::kZeroVector);
  EXPECT_EQ(g.features.frame(1)[0], 0.0);
}

TEST(GesturePreprocess, InvalidEndsAreDropped) {
  core::RawGesture g =
      rawOf({0, 1, 2, 3, 4, 5, 6}, 1, {false, false, true, true, false, true, false});
  ASSERT_TRUE(core::dropInvalidEnds(&g).ok());
  EXPECT_EQ(g.features.data, (std::vector<double>{2, 3, 4, 5}));
  EXPECT_FALSE(g.usable(2));  // the interior one is the next rule's business
  core::RawGesture none = rawOf({0, 1}, 1, {false, false});
  EXPECT_EQ(core::dropInvalidEnds(&none).drop, core::GestureDrop::kAllInvalid);
}

TEST(GesturePreprocess, InteriorRunsAreInterpolatedExactly) {
  // A = (1, 2, 3), B = (5, 6, 7), three frames missing: A + a/4 (B - A), a = 1..3.
  core::RawGesture g =
      rawOf({1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 5, 6, 7}, 3, {true, false, false, false, true});
  ASSERT_TRUE(core::interpolateInvalidRuns(&g, 5, /*unit_vectors=*/0).ok());
  EXPECT_EQ(g.features.data, (std::vector<double>{1, 2, 3, 2, 3, 4, 3, 4, 5, 4, 5, 6, 5, 6, 7}));
  for (int t = 0; t < 5; ++t) EXPECT_TRUE(g.usable(t));
}

TEST(GesturePreprocess, InterpolatedDirectionsAreRenormalised) {
  core::RawGesture g;
  g.features = core::TimeSeries(3, core::kGestureFeatureDimension);
  g.defects = {core::FrameDefect::kNone, core::FrameDefect::kNotValid, core::FrameDefect::kNone};
  for (int v = 0; v < core::kGestureUnitVectors; ++v) {
    g.features.frame(0)[3 * v + 2] = -1.0;  // (0, 0, -1)
    g.features.frame(2)[3 * v + 1] = 1.0;   // (0, 1, 0)
  }
  ASSERT_TRUE(core::interpolateInvalidRuns(&g, 5).ok());
  for (int v = 0; v < core::kGestureUnitVectors; ++v) {
    EXPECT_DOUBLE_EQ(g.features.frame(1)[3 * v + 0], 0.0);
    EXPECT_DOUBLE_EQ(g.features.frame(1)[3 * v + 1], std::sqrt(0.5));
    EXPECT_DOUBLE_EQ(g.features.frame(1)[3 * v + 2], -std::sqrt(0.5));
  }
}

TEST(GesturePreprocess, RunOfFiveIsFilledRunOfSixDropsTheSample) {
  for (int run : {5, 6}) {
    std::vector<double> values;
    std::vector<bool> usable;
    for (int t = 0; t < 20; ++t) {
      values.push_back(t);
      usable.push_back(!(t >= 7 && t < 7 + run));
    }
    core::RawGesture g = rawOf(values, 1, usable);
    const core::GestureCheck c = core::interpolateInvalidRuns(&g, 5, 0);
    if (run == 5) {
      ASSERT_TRUE(c.ok()) << c.reason;
      for (int t = 0; t < 20; ++t)
        EXPECT_NEAR(g.features.data[t], t, 1e-12);  // a line stays a line
    } else {
      EXPECT_EQ(c.drop, core::GestureDrop::kInvalidRunTooLong);
      EXPECT_NE(c.reason.find("run of 6"), std::string::npos) << c.reason;
    }
  }
}

TEST(GesturePreprocess, MotionlessEndsAreTrimmedUpToThirtyPercent) {
  // 30 frames: 9 trimmed (30 %) is accepted, 10 is not.
  core::TimeSeries s = rampWithStillEnds(30, 4, 5, 0.02);
  int front = -1, back = -1;
  core::GestureCheck c = core::trimMotionless(&s, {}, &front, &back);
  ASSERT_TRUE(c.ok()) << c.reason;
  EXPECT_EQ(front, 4);
  EXPECT_EQ(back, 5);
  ASSERT_EQ(s.length(), 21);
  EXPECT_NEAR(s.frame(0)[0], 0.0 - 0.02, 1e-12);  // frame 4: the last still frame before the motion
  EXPECT_NEAR(s.frame(20)[0], 20.0 - 0.02, 1e-12);  // frame 24: the first still frame after it

  core::TimeSeries t = rampWithStillEnds(30, 5, 5, 0.02);
  c = core::trimMotionless(&t, {}, &front, &back);
  EXPECT_EQ(c.drop, core::GestureDrop::kTrimmedTooMuch);
  EXPECT_EQ(front + back, 10);
  EXPECT_EQ(t.length(), 30);  // untouched when dropped
  // A looser limit accepts it.
  core::TrimOptions loose;
  loose.max_trim_fraction = 0.4;
  EXPECT_TRUE(core::trimMotionless(&t, loose).ok());
  EXPECT_EQ(t.length(), 20);

  // Jitter above the threshold (here 30 % of the largest motion) is motion, not stillness.
  core::TimeSeries jittery = rampWithStillEnds(30, 4, 5, 0.4);
  c = core::trimMotionless(&jittery, {}, &front, &back);
  EXPECT_TRUE(c.ok());
  EXPECT_EQ(front + back, 0);

  core::TimeSeries still(10, 2);
  EXPECT_EQ(core::trimMotionless(&still, {}).drop, core::GestureDrop::kNoMotion);
}

TEST(GesturePreprocess, HandMustPointUp) {
  auto series = [](double tilt_deg) {
    core::TimeSeries s(10, core::kGestureFeatureDimension);
    const double a = tilt_deg * kPi / 180.0;
    for (int t = 0; t < 10; ++t) {
      s.frame(t)[core::kHandDirectionOffset + 1] = std::sin(a);
      s.frame(t)[core::kHandDirectionOffset + 2] = -std::cos(a);
    }
    return s;
  };
  double angle = 0.0;
  EXPECT_TRUE(core::checkHandUp(series(0.0), {}, &angle).ok());
  EXPECT_NEAR(angle, 0.0, 1e-6);
  EXPECT_TRUE(core::checkHandUp(series(40.0), {}, &angle).ok());
  EXPECT_NEAR(angle, 40.0, 1e-9);
  EXPECT_EQ(core::checkHandUp(series(50.0), {}).drop, core::GestureDrop::kHandNotUp);
  EXPECT_EQ(core::checkHandUp(series(180.0), {}).drop,
            core::GestureDrop::kHandNotUp);  // pointing down
  core::HandUpOptions wide;
  wide.max_angle_deg = 60.0;
  EXPECT_TRUE(core::checkHandUp(series(50.0), wide).ok());
  core::HandUpOptions other;
  other.up = {0.0, 2.0, 0.0};  // need not be unit
  EXPECT_TRUE(core::checkHandUp(series(90.0), other).ok());
  EXPECT_EQ(core::checkHandUp(core::TimeSeries(5, 9), {}).drop, core::GestureDrop::kWrongDimension);
}

TEST(GesturePreprocess, FullPipelineFromHandFrames) {
  std::vector<core::HandFrame> frames;
  for (int t = 0; t < 30; ++t)
    frames.push_back(handFrame(t < 3 ? 0.0 : std::min(1.2, 0.05 * (t - 2)), t + 1));
  frames[0].valid = false;                               // dropped end
  frames[12].valid = frames[13].valid = false;           // filled
  frames[29].fingers[0].direction = core::Vec3::Zero();  // dropped end
  const core::RawGesture raw = core::rawGestureFromFrames(frames);
  core::TimeSeries out;
  const core::GestureCheck c = core::preprocessGesture(raw, {}, &out);
  ASSERT_TRUE(c.ok()) << c.reason;
  // Frames 1..28 survive the ends; the still start (frames 1, 2 equal) loses frame 1; the
  // bend saturates at 1.2 rad from frame 26, so frames 27 and 28 are trimmed.
  EXPECT_EQ(out.length(), 28 - 1 - 2);
  for (int t = 0; t < out.length(); ++t)
    for (int v = 0; v < core::kGestureUnitVectors; ++v) {
      const double* u = out.frame(t) + 3 * v;
      EXPECT_NEAR(std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), 1.0, 1e-12);
    }

  // Hand pointing down: refused; and accepted again with the check off.
  std::vector<core::HandFrame> down = frames;
  for (core::HandFrame& f : down) f.hand_direction = core::Vec3(0.0, 0.0, 1.0);
  EXPECT_EQ(core::preprocessGesture(core::rawGestureFromFrames(down), {}, &out).drop,
            core::GestureDrop::kHandNotUp);
  core::GesturePreprocessOptions no_check;
  no_check.check_hand_up = false;
  EXPECT_TRUE(core::preprocessGesture(core::rawGestureFromFrames(down), no_check, &out).ok());
}

TEST(GesturePreprocess, MalformedInputIsRefusedWithAReason) {
  core::TimeSeries out;
  const core::GesturePreprocessOptions o;
  EXPECT_EQ(core::preprocessGesture(core::RawGesture{core::TimeSeries(0, 21), {}}, o, &out).drop,
            core::GestureDrop::kEmpty);
  EXPECT_EQ(core::preprocessGesture(rawOf({1, 2}, 1, {true, true}), o, &out).drop,
            core::GestureDrop::kWrongDimension);
  core::RawGesture mismatched{core::TimeSeries(3, 21), {core::FrameDefect::kNone}};
  EXPECT_EQ(core::preprocessGesture(mismatched, o, &out).drop, core::GestureDrop::kWrongDimension);
  core::RawGesture nan{core::TimeSeries(3, 21),
                       std::vector<core::FrameDefect>(3, core::FrameDefect::kNone)};
  nan.features.frame(1)[4] = std::nan("");
  const core::GestureCheck c = core::preprocessGesture(nan, o, &out);
  EXPECT_EQ(c.drop, core::GestureDrop::kNonFinite);
  EXPECT_NE(c.reason.find("frame 1"), std::string::npos);
  core::RawGesture invalid{core::TimeSeries(3, 21),
                           std::vector<core::FrameDefect>(3, core::FrameDefect::kNotValid)};
  invalid.features.frame(1)[4] = std::nan("");  // garbage in unusable frames is fine
  EXPECT_EQ(core::preprocessGesture(invalid, o, &out).drop, core::GestureDrop::kAllInvalid);

  std::vector<core::HandFrame> few;
  for (int t = 0; t < 6; ++t) few.push_back(handFrame(0.1 * t, t + 1));
  const core::GestureCheck short_check =
      core::preprocessGesture(core::rawGestureFromFrames(few), o, &out);
  EXPECT_EQ(short_check.drop, core::GestureDrop::kTooShort);
  EXPECT_STREQ(core::gestureDropName(short_check.drop), "too_short");
}
