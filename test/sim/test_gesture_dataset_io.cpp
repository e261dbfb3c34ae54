// Gesture frame files to classifier data: written and read back as frame files, grouped into
// recordings, pre-processed (thesis 5.2) into a GestureDataset; and end to end, a DTW trained
// on some simulated subjects recognises gestures of unseen ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/gesture_recording.h"
#include "test_human_hand.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

const HandModel& model() { return sign_hand::test::humanHand(); }

GestureRecordingConfig noiseFree(int first_subject, int subjects, int samples = 1) {
  GestureRecordingConfig c;
  c.first_subject = first_subject;
  c.subjects = subjects;
  c.samples_per_subject = samples;
  c.tracking.enabled = false;
  return c;
}

}  // namespace

TEST(GestureDatasetIo, FrameFileRoundTripKeepsEveryRecording) {
  GestureRecordingConfig c = noiseFree(5, 2, 2);
  c.gestures = {"grab", "ok"};
  const auto rows = generateGestureRecordings(model(), c);
  const std::string path = ::testing::TempDir() + "gesture_io.csv";
  writeFrameFile(path, rows, describeGestureRecordings(c));
  const FrameFileReadResult read = readFrameFile(path);
  std::remove(path.c_str());
  EXPECT_EQ(read.rows_dropped, 0u);
  ASSERT_EQ(read.frames.size(), rows.size());
  const auto recordings = groupGestureRecordings(read.frames);
  ASSERT_EQ(recordings.size(), 2u * 2u * 2u);
  // File order: subject, gesture, sample.
  EXPECT_EQ(recordings[0].subject, "s05");
  EXPECT_EQ(recordings[0].label, "grab");
  EXPECT_EQ(recordings[1].sample, 1);
  EXPECT_EQ(recordings[2].label, "ok");
  EXPECT_EQ(recordings[7].subject, "s06");
  for (const auto& r : recordings) EXPECT_EQ(r.frames.size(), 30u);
}

TEST(GestureDatasetIo, GroupingSplitsOnSubjectLabelAndSampleAndSkipsTransitions) {
  std::vector<LabelledFrame> rows(7);
  const char* labels[] = {"grab", "grab", "", "grab", "grab", "no", "no"};
  const int samples[] = {0, 0, 0, 1, 1, 1, 1};
  for (int i = 0; i < 7; ++i) {
    rows[i].subject = i < 6 ? "s01" : "s02";
    rows[i].label = labels[i];
    rows[i].sample = samples[i];
  }
  const auto g = groupGestureRecordings(rows);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].frames.size(), 2u);
  EXPECT_EQ(g[1].sample, 1);
  EXPECT_EQ(g[1].frames.size(), 2u);
  EXPECT_EQ(g[2].label, "no");
  EXPECT_EQ(g[3].subject, "s02");
}

TEST(GestureDatasetIo, PreparedSamplesAndDropReasons) {
  GestureRecordingConfig c = noiseFree(0, 1);
  auto recordings = groupGestureRecordings(generateGestureRecordings(model(), c));
  // A recording with no hand at all, and one of a class the model does not know.
  GestureRecording empty = recordings[0];
  for (auto& f : empty.frames) f = HandFrame{};
  recordings.push_back(empty);
  GestureRecording stranger = recordings[1];
  stranger.label = "wave";
  recordings.push_back(stranger);

  const PreparedGestures p = prepareGestures(recordings, gestureNames());
  EXPECT_EQ(p.recordings, 12u);
  EXPECT_EQ(p.data.size(), 10u);
  EXPECT_EQ(p.data.dimension, kGestureFeatureDimension);
  EXPECT_EQ(p.data.feature_name, kGestureFeatureName);
  EXPECT_EQ(p.dropped.at("all_invalid"), 1u);
  EXPECT_EQ(p.dropped.at("unknown_class"), 1u);
  EXPECT_EQ(p.droppedTotal(), 2u);
  EXPECT_EQ(p.messages.size(), 2u);
  EXPECT_NO_THROW(checkGestureDataset(p.data, "test", 1));
  for (std::size_t i = 0; i < p.data.size(); ++i) {
    EXPECT_EQ(p.data.class_names[p.data.labels[i]], gestureNames()[i]);
    EXPECT_GE(p.data.samples[i].length(), 21);  // at most 30 % trimmed
    EXPECT_EQ(p.subjects[i], "s00");
  }
}

TEST(GestureDatasetIo, DtwRecognisesUnseenSubjectsEndToEnd) {
  const PreparedGestures train = prepareGestures(
      groupGestureRecordings(generateGestureRecordings(model(), noiseFree(0, 4))), gestureNames());
  const PreparedGestures test = prepareGestures(
      groupGestureRecordings(generateGestureRecordings(model(), noiseFree(10, 2))), gestureNames());
  // A slow performance can leave too much stillness for the 30 % trimming rule; the thesis
  // re-recorded those. Most recordings must pass.
  ASSERT_GE(train.data.size(), 36u);
  ASSERT_GE(test.data.size(), 18u);
  DtwClassifier dtw;  // the thesis' parameters
  dtw.train(train.data);
  int correct = 0, accepted_correct = 0;
  for (std::size_t i = 0; i < test.data.size(); ++i) {
    const DtwPrediction p = dtw.predict(test.data.samples[i]);
    correct += p.label == test.data.labels[i];
    accepted_correct += p.label == test.data.labels[i] && !p.rejected;
  }
  // Two unseen signers: nearly all right by distance; the thesis' tight rejection (gamma 0.25)
  // may refuse a few.
  const int n = static_cast<int>(test.data.size());
  EXPECT_GE(correct, n - 1);
  EXPECT_GE(accepted_correct, n - 4);
}
