// Thesis 4.2 pre-processing, rule by rule (validation, ordering, velocity gate, averaging),
// and the static training pipeline that chains them into a feature dataset.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/features/posture_feature.h"
#include "sign_hand/preprocess/frame_average.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/preprocess/static_gate.h"

using namespace sign_hand::core;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The vector-returning compute() of the base class (the derived override hides it).
std::vector<double> thesisFeature(const HandFrame& f) {
  const ThesisDistanceFeature feature;
  return static_cast<const PostureFeature&>(feature).compute(f);
}

// A plausible, valid, still left hand 30 cm above the device.
HandFrame goodFrame(std::int64_t id = 1) {
  HandFrame f;
  f.frame_id = id;
  f.stamp = 10.0 + id / 120.0;
  f.valid = true;
  f.side = HandSide::kLeft;
  f.hands_in_view = 1;
  f.confidence = 0.9;
  f.palm_position = Vec3(0.0, 0.30, 0.0);
  f.palm_normal = Vec3(0, 0, 1);
  f.hand_direction = Vec3(0, 1, 0);
  for (int i = 0; i < kFingerCount; ++i) {
    Finger& fi = f.fingers[i];
    const double x = -0.04 + 0.02 * i;
    for (int j = 0; j < kJointCount; ++j) fi.joints[j] = Vec3(x, 0.30 + 0.02 * j, 0.0);
    fi.tip_position = fi.joints[kTip];
    fi.direction = Vec3(0, 1, 0);
    fi.is_extended = true;
  }
  return f;
}

FrameDefect defectOf(const HandFrame& f, std::string* field = nullptr, ValidationOptions o = {}) {
  return validateFrame(f, o, field);
}

}  // namespace

// ---- validateFrame -----------------------------------------------------------------------

TEST(ValidateFrame, GoodFramePasses) { EXPECT_EQ(defectOf(goodFrame()), FrameDefect::kNone); }

TEST(ValidateFrame, DeviceFlaggedInvalid) {
  HandFrame f = goodFrame();
  f.valid = false;
  EXPECT_EQ(defectOf(f), FrameDefect::kNotValid);
}

TEST(ValidateFrame, NaNAndInfinityAnywhereAreNonFinite) {
  std::string field;
  HandFrame f = goodFrame();
  f.palm_position.y() = kNaN;
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kNonFinite);
  EXPECT_EQ(field, "palm_position");

  f = goodFrame();
  f.fingers[1].tip_position.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kNonFinite);
  EXPECT_EQ(field, "index.tip_position");

  f = goodFrame();
  f.fingers[4].tip_velocity.z() = kNaN;
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kNonFinite);
  EXPECT_EQ(field, "pinky.tip_velocity");

  f = goodFrame();
  f.fingers[2].joints[kPip].x() = kNaN;
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kNonFinite);
  EXPECT_EQ(field, "middle.joints");

  f = goodFrame();
  f.stamp = kNaN;
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kNonFinite);
  EXPECT_EQ(field, "stamp");
}

TEST(ValidateFrame, ZeroLengthDirectionsAreZeroVectors) {
  std::string field;
  HandFrame f = goodFrame();
  f.palm_normal = Vec3::Zero();
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kZeroVector);
  EXPECT_EQ(field, "palm_normal");

  f = goodFrame();
  f.hand_direction = Vec3(0.1, 0.1, 0.0);  // far from unit length: broken data
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kZeroVector);
  EXPECT_EQ(field, "hand_direction");

  f = goodFrame();
  f.fingers[3].direction = Vec3::Zero();
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kZeroVector);
  EXPECT_EQ(field, "ring.direction");
}

TEST(ValidateFrame, FingerWithoutDataIsMissing) {
  std::string field;
  HandFrame f = goodFrame();
  // Everything at the origin. (Set explicitly: Finger{} leaves the joints uninitialised,
  // Eigen's default constructor does not zero.)
  f.fingers[4].tip_position.setZero();
  for (Vec3& j : f.fingers[4].joints) j.setZero();
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kMissingFinger);
  EXPECT_EQ(field, "pinky");

  // One joint at the origin is a position, not a missing finger (here 30 cm from the next
  // joint, so the plausibility gate calls the bone implausible instead).
  f = goodFrame();
  f.fingers[0].joints[kCarpal] = Vec3::Zero();
  EXPECT_EQ(defectOf(f, &field), FrameDefect::kImplausibleHand);
  EXPECT_EQ(field, "thumb.bone0");
}

TEST(ValidateFrame, MultipleHandsOnlyWhenRefused) {
  HandFrame f = goodFrame();
  f.hands_in_view = 2;
  EXPECT_EQ(defectOf(f), FrameDefect::kNone);
  ValidationOptions strict;
  strict.reject_multiple_hands = true;
  EXPECT_EQ(defectOf(f, nullptr, strict), FrameDefect::kMultipleHands);
}

TEST(StreamOrder, TimeGoingBackwardsIsRefused) {
  StreamOrder order;
  EXPECT_TRUE(order.accept(goodFrame(10)));
  EXPECT_TRUE(order.accept(goodFrame(11)));
  EXPECT_FALSE(order.accept(goodFrame(11)));  // repeated id
  HandFrame back = goodFrame(12);
  back.stamp = goodFrame(5).stamp;  // id forward, stamp backward
  EXPECT_FALSE(order.accept(back));
  EXPECT_FALSE(order.accept(goodFrame(9)));
  EXPECT_TRUE(order.accept(goodFrame(12)));
}

TEST(StreamOrder, SourceRestartIsReportedOnceThenAccepted) {
  StreamOrder order;
  EXPECT_TRUE(order.accept(goodFrame(50000)));
  EXPECT_FALSE(order.accept(goodFrame(3)));  // device replugged: ids restart
  EXPECT_TRUE(order.accept(goodFrame(4)));
  EXPECT_TRUE(order.accept(goodFrame(5)));
}

TEST(DefectCounter, CountsPerReason) {
  DefectCounter c;
  EXPECT_EQ(c.summary(), "none");
  c.add(FrameDefect::kNotValid);
  c.add(FrameDefect::kNotValid);
  c.add(FrameDefect::kTimeBackwards);
  EXPECT_EQ(c.total(), 3u);
  EXPECT_EQ(c.count(FrameDefect::kNotValid), 2u);
  EXPECT_EQ(c.summary(), "not_valid=2 time_backwards=1");
}

// ---- velocity gate (thesis: all speeds below 10 mm/s) -------------------------------------

TEST(StaticGate, BelowAtAndAboveTenMillimetresPerSecond) {
  const StaticGate gate;
  EXPECT_DOUBLE_EQ(gate.max_speed, 0.010);
  HandFrame f = goodFrame();
  EXPECT_TRUE(gate.isStill(f));
  f.palm_velocity = Vec3(0.0099, 0, 0);
  EXPECT_TRUE(gate.isStill(f));
  f.palm_velocity = Vec3(0.010, 0, 0);  // exactly the threshold: not "less than"
  EXPECT_FALSE(gate.isStill(f));
  f.palm_velocity = Vec3(0, 0, -0.0101);
  EXPECT_FALSE(gate.isStill(f));
}

TEST(StaticGate, AnySingleFingertipCanFailIt) {
  const StaticGate gate;
  for (int i = 0; i < kFingerCount; ++i) {
    HandFrame f = goodFrame();
    f.fingers[i].tip_velocity = Vec3(0, 0.011, 0);
    EXPECT_FALSE(gate.isStill(f)) << fingerName(i);
    f.fingers[i].tip_velocity = Vec3(0, 0.009, 0);
    EXPECT_TRUE(gate.isStill(f)) << fingerName(i);
  }
  HandFrame f = goodFrame();
  f.fingers[2].tip_velocity = Vec3(0.003, 0.004, 0);  // 5 mm/s
  f.palm_velocity = Vec3(0, 0, 0.002);
  EXPECT_NEAR(StaticGate::maxSpeed(f), 0.005, 1e-15);
}

TEST(StaticGate, NaNVelocityIsNotStill) {
  HandFrame f = goodFrame();
  f.fingers[1].tip_velocity.x() = kNaN;
  EXPECT_FALSE(StaticGate{}.isStill(f));
}

// ---- moving-average refinement ------------------------------------------------------------

TEST(BlockAverager, AveragesEachFullBlockOnce) {
  BlockAverager avg(3);
  std::optional<HandFrame> out;
  for (int i = 1; i <= 3; ++i) {
    HandFrame f = goodFrame(i);
    f.palm_position.x() = 0.01 * i;  // 1, 2, 3 cm
    f.fingers[0].tip_position.z() = -0.03 * i;
    f.palm_normal = i == 3 ? Vec3(1, 0, 0) : Vec3(0, 0, 1);
    out = avg.add(f);
    if (i < 3) {
      EXPECT_FALSE(out);
    }
  }
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->palm_position.x(), 0.02, 1e-15);
  EXPECT_NEAR(out->fingers[0].tip_position.z(), -0.06, 1e-15);
  EXPECT_NEAR(out->palm_normal.norm(), 1.0, 1e-15);  // directions re-normalised
  EXPECT_NEAR(out->palm_normal.x(), 1.0 / std::sqrt(5.0), 1e-15);
  EXPECT_EQ(out->frame_id, 3);  // identity of the newest frame
  EXPECT_DOUBLE_EQ(out->stamp, goodFrame(3).stamp);
  // The next block starts afresh.
  EXPECT_FALSE(avg.add(goodFrame(4)));
  EXPECT_FALSE(avg.add(goodFrame(5)));
  out = avg.add(goodFrame(6));
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->palm_position.x(), 0.0, 1e-15);
}

TEST(SlidingAverager, AveragesTheLastWindow) {
  SlidingAverager avg(3.0 / 120.0);  // three frames at 120 frames/s
  std::vector<double> means;
  for (int i = 1; i <= 5; ++i) {
    HandFrame f = goodFrame(i);
    f.fingers[2].tip_position.y() = 0.1 * i;
    if (auto out = avg.add(f)) means.push_back(out->fingers[2].tip_position.y());
  }
  ASSERT_EQ(means.size(), 3u);  // frames 1-3, 2-4, 3-5
  EXPECT_NEAR(means[0], 0.2, 1e-15);
  EXPECT_NEAR(means[1], 0.3, 1e-15);
  EXPECT_NEAR(means[2], 0.4, 1e-15);
  avg.reset();
  EXPECT_EQ(avg.size(), 0u);
  EXPECT_FALSE(avg.add(goodFrame(6)));
}

TEST(SlidingAverager, TheWindowIsInSecondsWhateverTheFrameRate) {
  // 0.05 s: 6 frames at 120 frames/s, 3 at 60 frames/s, one frame when the window is 0.
  for (const int rate : {120, 60}) {
    SlidingAverager avg(0.05);
    int first_out = 0;
    for (int i = 1; i <= 20; ++i) {
      HandFrame f = goodFrame(i);
      f.stamp = 10.0 + static_cast<double>(i) / rate;
      if (avg.add(f) && first_out == 0) first_out = i;
    }
    EXPECT_EQ(first_out, rate == 120 ? 6 : 3) << rate;
    EXPECT_EQ(avg.size(), rate == 120 ? 6u : 3u) << rate;
  }
  SlidingAverager none(0.0);
  EXPECT_TRUE(none.add(goodFrame(1)));
  EXPECT_EQ(none.size(), 1u);
}

// ---- the static training pipeline --------------------------------------------------------

namespace {

LabelledFrame labelled(const std::string& label, int id, const std::string& subject = "s01",
                       const std::string& position = "centre") {
  LabelledFrame lf;
  lf.frame = goodFrame(id);
  lf.label = label;
  lf.subject = subject;
  lf.position = position;
  return lf;
}

}  // namespace

TEST(PostureDataset, NaturalClassOrderIsDigitsThenLetters) {
  EXPECT_EQ(naturalClassOrder({"Y", "10", "2", "A", "0", "9", "B", "2"}),
            (std::vector<std::string>{"0", "2", "9", "10", "A", "B", "Y"}));
}

TEST(PostureDataset, DropsCountsAndAveragesAsThesis42) {
  std::vector<LabelledFrame> frames;
  int id = 0;
  // Class "5": 25 good frames plus one of each defect, moving and out of order frames.
  for (int i = 0; i < 25; ++i) frames.push_back(labelled("5", ++id));
  frames[3].frame.valid = false;                        // not_valid
  frames[4].frame.palm_position.x() = kNaN;             // non_finite
  frames[5].frame.fingers[1].direction = Vec3::Zero();  // zero_vector
  frames[6].frame.palm_velocity = Vec3(0.02, 0, 0);     // moving (20 mm/s)
  frames[7].frame.frame_id = 1;                         // time backwards
  // Class "A": 20 good frames, from another subject.
  for (int i = 0; i < 20; ++i) frames.push_back(labelled("A", ++id, "s02"));
  // An unlabelled frame and one of a class not asked for.
  frames.push_back(labelled("", ++id));
  frames.push_back(labelled("Z", ++id));

  PostureDatasetOptions options;
  // The shipped default (issue 10 item 3: oriented_pose_feature.h); the values below are the
  // thesis' 9-D (4.2-4.3), so this test asks for it by name.
  EXPECT_EQ(options.feature, "sightline_pose_35d");
  options.feature = "thesis_distances_9d";
  options.block_seconds = 0.0;  // blocks in frames
  options.block_size = 10;
  PostureDatasetReport report;
  const PostureDataset d = buildPostureDataset(frames, {"5", "A"}, options, &report);

  EXPECT_EQ(report.frames_in, frames.size());
  EXPECT_EQ(report.defects.count(FrameDefect::kNotValid), 1u);
  EXPECT_EQ(report.defects.count(FrameDefect::kNonFinite), 1u);
  EXPECT_EQ(report.defects.count(FrameDefect::kZeroVector), 1u);
  EXPECT_EQ(report.defects.count(FrameDefect::kTimeBackwards), 1u);
  EXPECT_EQ(report.frames_moving, 1u);
  EXPECT_EQ(report.frames_unknown_label, 2u);
  EXPECT_EQ(report.groups, 2u);
  // "5": 25 - 5 dropped = 20 -> 2 blocks; "A": 20 -> 2 blocks.
  EXPECT_EQ(report.frames_averaged, 40u);
  EXPECT_EQ(report.frames_incomplete_block, 0u);
  ASSERT_EQ(report.rows, 4u);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"5", "A"}));
  EXPECT_EQ(d.labels, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(d.subjects, (std::vector<std::string>{"s01", "s01", "s02", "s02"}));
  EXPECT_EQ(d.classCounts(), (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(d.feature_name, "thesis_distances_9d");
  EXPECT_EQ(d.dimension, 9);
  // The rows are the feature of the averaged (here: identical) frames.
  const std::vector<double> expected = thesisFeature(goodFrame());
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(d.row(0)[k], expected[k], 1e-15);
  EXPECT_NE(report.summary().find("rows=4"), std::string::npos);
}

TEST(PostureDataset, BlocksDoNotSpanGroupsAndLeftoversAreCounted) {
  std::vector<LabelledFrame> frames;
  int id = 0;
  // Interleaved positions of one class: each position is its own group.
  for (int i = 0; i < 15; ++i) {
    frames.push_back(labelled("1", ++id, "s01", "up"));
    frames.push_back(labelled("1", ++id, "s01", "down"));
  }
  // Positions differ in where the fingertip sits: averaged rows must not mix them.
  for (LabelledFrame& f : frames)
    if (f.position == "down") f.frame.fingers[1].tip_position.y() += 0.02;
  PostureDatasetOptions options;
  options.feature = "thesis_distances_9d";  // the values below are the thesis' 9-D
  options.block_seconds = 0.0;
  options.block_size = 4;
  options.min_partial_block = 1.0;  // a partial block is never kept
  PostureDatasetReport report;
  const PostureDataset d = buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(report.groups, 2u);
  EXPECT_EQ(d.size(), 6u);  // 15 -> 3 blocks of 4 per group
  EXPECT_EQ(report.frames_incomplete_block, 6u);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"1"}));
  HandFrame down = goodFrame();
  down.fingers[1].tip_position.y() += 0.02;
  EXPECT_NEAR(d.row(0)[1], thesisFeature(goodFrame())[1], 1e-15);  // first group ("up") first
  EXPECT_NEAR(d.row(3)[1], thesisFeature(down)[1], 1e-12);
}

TEST(PostureDataset, AveragingIsTheMeanOfTheBlock) {
  std::vector<LabelledFrame> frames;
  for (int i = 0; i < 4; ++i) {
    frames.push_back(labelled("3", i + 1));
    frames.back().frame.fingers[0].tip_position.x() += 0.001 * i;  // jitter 0..3 mm
  }
  PostureDatasetOptions options;
  options.feature = "thesis_distances_9d";  // the values below are the thesis' 9-D
  options.block_seconds = 0.0;
  options.block_size = 4;
  const PostureDataset d = buildPostureDataset(frames, {}, options);
  ASSERT_EQ(d.size(), 1u);
  HandFrame mean = goodFrame();
  mean.fingers[0].tip_position.x() += 0.0015;
  const std::vector<double> expected = thesisFeature(mean);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(d.row(0)[k], expected[k], 1e-12) << k;
}

TEST(PostureDataset, BadOptionsAreRefused) {
  const std::vector<LabelledFrame> frames = {labelled("1", 1)};
  PostureDatasetOptions options;
  options.feature = "no_such_feature";
  EXPECT_THROW(buildPostureDataset(frames, {}, options), std::invalid_argument);
  EXPECT_THROW(buildPostureDataset(frames, {"1", "1"}), std::invalid_argument);
  EXPECT_THROW(buildPostureDataset(frames, {"two words"}), std::invalid_argument);
}

TEST(PostureDataset, BlocksInSecondsKeepALongEnoughPartialLastBlock) {
  // 120 fps: 0.08 s blocks hold 10 frames. 25 frames -> 2 full blocks and 5 frames left
  // (0.0417 s, 52 % of a block): kept at min_partial_block 0.5, dropped at 0.6.
  std::vector<LabelledFrame> frames;
  for (int i = 0; i < 25; ++i) frames.push_back(labelled("2", i + 1));
  // A short recording of another subject: 4 frames (42 % of a block), never a full block.
  for (int i = 0; i < 4; ++i) frames.push_back(labelled("2", 100 + i, "s02"));
  PostureDatasetOptions options;  // block_seconds 0.08, min_partial_block 0.5
  PostureDatasetReport report;
  PostureDataset d = buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(d.size(), 3u);
  EXPECT_EQ(report.partial_blocks_kept, 1u);
  EXPECT_EQ(report.frames_averaged, 25u);
  EXPECT_EQ(report.frames_incomplete_block, 4u);  // s02: 4 frames
  options.min_partial_block = 0.3;
  d = buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(d.size(), 4u);  // now s02's short recording yields a row too
  EXPECT_EQ(d.subjects.back(), "s02");
  options.min_partial_block = 0.6;
  d = buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(report.frames_incomplete_block, 9u);
  // The same frames at 60 fps (stamps twice as far apart): 0.08 s is 5 frames a block.
  for (LabelledFrame& f : frames) f.frame.stamp = 10.0 + 2.0 * (f.frame.stamp - 10.0);
  options.min_partial_block = 0.5;
  d = buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(d.size(), 5u + 1u);  // 25 frames: 5 blocks; s02's 4 frames: 80 % of a block
  options.block_seconds = -1.0;
  EXPECT_THROW(buildPostureDataset(frames, {}, options), std::invalid_argument);
}

TEST(PostureDataset, AShortRecordingOfAveragedFramesKeepsItsLastFrame) {
  // Issue 10's real static set: about 11 frames a recording, each the average of several
  // device frames, so 1/12 s apart: every frame is a 0.08 s block of its own. The last one,
  // alone in its block, takes the recording's mean interval (1/12 s, a full block): kept.
  std::vector<LabelledFrame> frames;
  for (int i = 0; i < 11; ++i) {
    frames.push_back(labelled("4", 10 * (i + 1)));
    frames.back().frame.stamp = 10.0 + i / 12.0;
  }
  // A recording of one frame has no interval to go by: dropped and counted.
  frames.push_back(labelled("4", 500, "s02"));
  PostureDatasetReport report;
  const PostureDataset d = buildPostureDataset(frames, {}, {}, &report);
  EXPECT_EQ(d.size(), 11u) << report.summary();
  EXPECT_EQ(report.partial_blocks_kept, 1u);
  EXPECT_EQ(report.frames_incomplete_block, 1u);
}

TEST(PostureDataset, FramesOfTheOtherHandTypeAreDroppedAndCounted) {
  // goodFrame() is a left hand; three frames of the recording flip to right (a hand-type flip
  // of the device), one reports no side (kept).
  std::vector<LabelledFrame> frames;
  for (int i = 0; i < 20; ++i) frames.push_back(labelled("5", i + 1));
  for (int i : {3, 4, 12}) frames[static_cast<std::size_t>(i)].frame.side = HandSide::kRight;
  frames[15].frame.side = HandSide::kUnknown;
  PostureDatasetOptions options;
  options.block_seconds = 0.0;
  options.block_size = 1;
  PostureDatasetReport report;
  const PostureDataset d = buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(report.frames_side_flipped, 3u);
  EXPECT_EQ(d.size(), 17u);
  EXPECT_NE(report.summary().find("side_flipped=3"), std::string::npos) << report.summary();
  // A right-handed signer's recording keeps its right frames: the majority decides.
  for (LabelledFrame& f : frames)
    f.frame.side = f.frame.side == HandSide::kLeft ? HandSide::kRight : HandSide::kLeft;
  frames[15].frame.side = HandSide::kUnknown;
  buildPostureDataset(frames, {}, options, &report);
  EXPECT_EQ(report.frames_side_flipped, 3u);
}
