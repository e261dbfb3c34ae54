// Static datasets: sizes, subjects that never overlap between training and test, frame files.
#include <gtest/gtest.h>

#include <set>

#include "sign_hand/data/frame_file.h"
#include "sign_hand/sim/posture_library.h"
#include "sign_hand/sim/static_dataset.h"
#include "test_human_hand.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

const HandModel& model() { return sign_hand::test::humanHand(); }

}  // namespace

TEST(SimStaticDataset, EverySubjectLabelPositionAndFrame) {
  StaticDatasetConfig c;
  c.subjects = 2;
  c.first_subject = 4;
  c.frames_per_position = 7;
  c.recordings_per_position = 2;
  const auto frames = generateStaticDataset(model(), c);
  EXPECT_EQ(frames.size(), 2u * 19u * 5u * 2u * 7u);
  std::set<std::string> subjects, labels, positions;
  std::set<int> samples;
  for (const auto& f : frames) {
    subjects.insert(f.subject);
    labels.insert(f.label);
    positions.insert(f.position);
    samples.insert(f.sample);
  }
  EXPECT_EQ(subjects, (std::set<std::string>{"s04", "s05"}));
  EXPECT_EQ(labels.size(), 19u);
  EXPECT_EQ(positions, (std::set<std::string>{"centre", "up", "down", "left", "right"}));
  EXPECT_EQ(samples, (std::set<int>{0, 1}));
  // One device clock per subject: ids and stamps only go forward.
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (frames[i].subject == frames[i - 1].subject) {
      EXPECT_GT(frames[i].frame.frame_id, frames[i - 1].frame.frame_id);
      EXPECT_GT(frames[i].frame.stamp, frames[i - 1].frame.stamp);
    }
}

TEST(SimStaticDataset, RriIsTheRobotAtTheCentre) {
  StaticDatasetConfig c;
  c.mode = Mode::kRri;
  c.subjects = 1;
  c.frames_per_position = 3;
  const auto frames = generateStaticDataset(model(), c);
  EXPECT_EQ(frames.size(), 16u * 3u);
  for (const auto& f : frames) {
    EXPECT_EQ(f.subject, "robot00");
    EXPECT_EQ(f.position, "centre");
    EXPECT_TRUE(hasPosture(Mode::kRri, f.label));
  }
}

TEST(SimStaticDataset, TestSubjectsAreNotTrainingSubjectsAndDoNotDependOnTheRange) {
  StaticDatasetConfig train;
  train.subjects = 2;
  train.first_subject = 0;
  train.frames_per_position = 2;
  train.labels = {"5"};
  train.positions = {"centre"};
  StaticDatasetConfig test = train;
  test.first_subject = 1;
  const auto a = generateStaticDataset(model(), train);  // s00, s01
  const auto b = generateStaticDataset(model(), test);   // s01, s02
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  // s01 is the same hand with the same posture whichever range asked for it ...
  EXPECT_EQ(a[2].subject, "s01");
  EXPECT_EQ(b[0].subject, "s01");
  EXPECT_EQ(a[2].frame.fingers[2].joints, b[0].frame.fingers[2].joints);
  // ... and s00 and s02 are different hands.
  EXPECT_NE(a[0].frame.fingers[2].tip_position, b[2].frame.fingers[2].tip_position);
}

TEST(SimStaticDataset, RoundTripsThroughAFrameFile) {
  StaticDatasetConfig c;
  c.subjects = 1;
  c.frames_per_position = 5;
  c.labels = {"L", "Y"};
  const auto frames = generateStaticDataset(model(), c);
  const std::string path = ::testing::TempDir() + "sim_dataset.csv";
  writeFrameFile(path, frames, describeDataset(c));
  FrameFileReadOptions o;
  for (const auto& l : postureLabels(Mode::kHri)) o.known_labels.insert(l);
  const FrameFileReadResult r = readFrameFile(path, o);
  EXPECT_EQ(r.rows_dropped, 0u);
  ASSERT_EQ(r.frames.size(), frames.size());
  EXPECT_EQ(r.frames[7].label, frames[7].label);
  EXPECT_TRUE(r.frames[7].frame.fingers[0].tip_position.isApprox(
      frames[7].frame.fingers[0].tip_position, 1e-5));
}

TEST(SimStaticDataset, BadConfigurationNamesTheField) {
  StaticDatasetConfig c;
  c.labels = {"5", "Z"};
  try {
    generateStaticDataset(model(), c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'Z'"), std::string::npos) << e.what();
  }
  StaticDatasetConfig p;
  p.positions = {"centre", "behind"};
  EXPECT_THROW(generateStaticDataset(model(), p), std::invalid_argument);
  StaticDatasetConfig f;
  f.frames_per_position = 0;
  EXPECT_THROW(generateStaticDataset(model(), f), std::invalid_argument);
}
