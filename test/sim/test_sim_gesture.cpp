// Simulated dynamic gestures (thesis 5.1-5.2): every gesture renders, rotation gestures roll
// the wrist and shape changes do not, the thesis' 0.2 s x 30 frame recording, determinism and
// disjoint subjects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/dynamic/gesture_feature.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/gesture_recording.h"
#include "test_human_hand.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

const HandModel& model() { return sign_hand::test::humanHand(); }

GestureRecordingConfig noiseFree(int first_subject, int subjects) {
  GestureRecordingConfig c;
  c.first_subject = first_subject;
  c.subjects = subjects;
  c.tracking.enabled = false;
  return c;
}

// The palm normal of a recording's frames, read through the 21-D gesture feature.
std::vector<Vec3> palmNormals(const GestureRecording& r) {
  const RawGesture raw = rawGestureFromFrames(r.frames);
  std::vector<Vec3> out;
  for (int t = 0; t < raw.length(); ++t) {
    const double* f = raw.features.frame(t);
    out.emplace_back(f[kPalmNormalOffset], f[kPalmNormalOffset + 1], f[kPalmNormalOffset + 2]);
  }
  return out;
}

double degreesBetween(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

TEST(SimGestureLibrary, TenGesturesWithValidKeyframes) {
  ASSERT_EQ(gestureNames().size(), 10u);
  for (const auto& name : gestureNames()) {
    const GestureSpec& g = gestureSpec(name);
    ASSERT_GE(g.keys.size(), 2u) << name;
    EXPECT_EQ(g.keys.front().at, 0.0) << name;
    EXPECT_EQ(g.keys.back().at, 1.0) << name;
    for (std::size_t k = 0; k < g.keys.size(); ++k) {
      EXPECT_NO_THROW(gestureHandshape(g.keys[k].shape)) << name;
      if (k > 0) {
        EXPECT_GT(g.keys[k].at, g.keys[k - 1].at) << name;
      }
    }
  }
  EXPECT_THROW(gestureSpec("wave"), std::invalid_argument);
  EXPECT_THROW(gestureHandshape("Z"), std::invalid_argument);
}

TEST(SimGestureRecording, ThirtyValidFramesEveryFifthOfASecond) {
  const auto rows = generateGestureRecordings(model(), noiseFree(3, 1));
  const auto recordings = groupGestureRecordings(rows);
  ASSERT_EQ(recordings.size(), 10u);
  for (const auto& r : recordings) {
    EXPECT_EQ(r.subject, "s03");
    ASSERT_EQ(r.frames.size(), 30u) << r.label;
    for (std::size_t t = 0; t < r.frames.size(); ++t) {
      EXPECT_EQ(validateFrame(r.frames[t]), FrameDefect::kNone) << r.label << " frame " << t;
      if (t > 0) {
        EXPECT_NEAR(r.frames[t].stamp - r.frames[t - 1].stamp, 0.2, 1e-9);
        EXPECT_EQ(r.frames[t].frame_id - r.frames[t - 1].frame_id, 24);
      }
    }
    EXPECT_NEAR(r.frames.back().stamp - r.frames.front().stamp, 5.8, 1e-9);
    RawGesture raw = rawGestureFromFrames(r.frames);
    EXPECT_TRUE(raw.features.finite()) << r.label;
  }
  for (const auto& row : rows) EXPECT_EQ(row.position, "free");
}

TEST(SimGestureRecording, RotationGesturesRollAndShapeChangesDoNot) {
  const auto recordings =
      groupGestureRecordings(generateGestureRecordings(model(), noiseFree(0, 3)));
  ASSERT_EQ(recordings.size(), 30u);
  for (const auto& r : recordings) {
    const std::vector<Vec3> n = palmNormals(r);
    // The widest angle between any two palm normals of the recording.
    double widest = 0.0;
    for (const Vec3& a : n)
      for (const Vec3& b : n) widest = std::max(widest, degreesBetween(a, b));
    if (gestureSpec(r.label).rotation) {
      // -35..-50 deg to +35..+50 deg, sampled every 0.2 s.
      EXPECT_GT(widest, 60.0) << r.subject << " " << r.label;
      EXPECT_LT(widest, 110.0) << r.subject << " " << r.label;
    } else {
      EXPECT_LT(widest, 12.0) << r.subject << " " << r.label;
    }
  }
}

TEST(SimGestureRecording, SameSeedSameRowsOtherSeedOtherRows) {
  GestureRecordingConfig c;
  c.subjects = 1;
  c.gestures = {"come", "love"};
  const auto a = generateGestureRecordings(model(), c);
  const auto b = generateGestureRecordings(model(), c);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(formatFrameRow(a[i]), formatFrameRow(b[i]));
  c.seed = 2;
  const auto other = generateGestureRecordings(model(), c);
  ASSERT_EQ(other.size(), a.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differing += formatFrameRow(a[i]) != formatFrameRow(other[i]);
  EXPECT_GT(differing, a.size() / 2);
}

TEST(SimGestureRecording, SubjectRangesNeverShareASigner) {
  GestureRecordingConfig train = noiseFree(0, 2), test = noiseFree(2, 2), both = noiseFree(0, 4);
  train.gestures = test.gestures = both.gestures = {"grab"};
  test.samples_per_subject = 2;
  std::set<std::string> train_ids, test_ids;
  for (const auto& r : generateGestureRecordings(model(), train)) train_ids.insert(r.subject);
  const auto test_rows = generateGestureRecordings(model(), test);
  for (const auto& r : test_rows) test_ids.insert(r.subject);
  EXPECT_EQ(train_ids, (std::set<std::string>{"s00", "s01"}));
  EXPECT_EQ(test_ids, (std::set<std::string>{"s02", "s03"}));
  // A subject depends on its index only: s02's first recording is the same whichever range
  // of subjects (and however many samples per subject) a set asks for.
  const GestureRecording* a = nullptr;
  const GestureRecording* b = nullptr;
  const auto recs_test = groupGestureRecordings(test_rows);
  const auto recs_both = groupGestureRecordings(generateGestureRecordings(model(), both));
  for (const auto& r : recs_test)
    if (r.subject == "s02" && r.sample == 0) a = &r;
  for (const auto& r : recs_both)
    if (r.subject == "s02") b = &r;
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->frames.size(), b->frames.size());
  for (std::size_t t = 0; t < a->frames.size(); ++t) {
    EXPECT_TRUE(a->frames[t].palm_position.isApprox(b->frames[t].palm_position, 1e-12)) << t;
    EXPECT_TRUE(
        a->frames[t].fingers[1].tip_position.isApprox(b->frames[t].fingers[1].tip_position, 1e-12))
        << t;
  }
}

TEST(SimGestureRecording, NoisyRecordingsHaveFaultsAndStillnessToTrim) {
  GestureRecordingConfig c;
  c.subjects = 3;
  const auto recordings = groupGestureRecordings(generateGestureRecordings(model(), c));
  std::size_t invalid = 0;
  int trimmed = 0;
  for (const auto& r : recordings) {
    for (const auto& f : r.frames) invalid += f.valid ? 0 : 1;
    RawGesture raw = rawGestureFromFrames(r.frames);
    if (!dropInvalidEnds(&raw).ok() || !interpolateInvalidRuns(&raw, 5).ok()) continue;
    int front = 0, back = 0;
    trimMotionless(&raw.features, TrimOptions{}, &front, &back);
    trimmed += front + back;
  }
  EXPECT_GT(invalid, 0u);
  EXPECT_GT(trimmed, static_cast<int>(recordings.size()));  // more than one frame a sample
}
