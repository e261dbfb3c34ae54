// The recorder's file (record/recording_file.h) with a session over simulated frames: a
// session interrupted mid-append is repaired and resumed, and the file it leaves is what the
// training pipeline reads.
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/record/posture_session.h"
#include "sign_hand/record/recording_file.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/static_dataset.h"

using namespace sign_hand::core;
namespace sim = sign_hand::sim;

namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "recording_" + name + "_" + std::to_string(::getpid()) +
         "/session.csv";
}

// The simulator's recordings of one subject, one group of frames per (label, position).
std::vector<std::vector<LabelledFrame>> simulatedRecordings() {
  static const sim::HandModel model =
      sim::HandModel::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  sim::StaticDatasetConfig c;
  c.first_subject = 4;
  c.subjects = 1;
  c.labels = {"1", "2"};
  c.positions = {"centre", "up"};
  c.frames_per_position = 300;
  const std::vector<LabelledFrame> frames = sim::generateStaticDataset(model, c);
  std::vector<std::vector<LabelledFrame>> groups;
  for (const LabelledFrame& f : frames) {
    if (groups.empty() || groups.back().back().label != f.label ||
        groups.back().back().position != f.position)
      groups.emplace_back();
    groups.back().push_back(f);
  }
  return groups;
}

PostureSessionConfig config() {
  PostureSessionConfig c;
  c.subject = "p07";
  c.labels = {"1", "2"};
  c.positions = {"centre", "up"};
  c.frames_per_position = 120;
  c.prepare_s = 0.2;
  c.max_unusable_fraction = 0.5;
  return c;
}

}  // namespace

TEST(RecordingFile, InterruptedSessionResumesAndLeavesATrainingFile) {
  const auto groups = simulatedRecordings();
  ASSERT_EQ(groups.size(), 4u);
  const std::string path = tempPath("resume");
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());

  // Feeds the simulator's recording of the prompted (label, position) until it is accepted.
  auto play = [&](PostureSession& s, RecordingFile& file, std::size_t item) {
    const PostureItem& want = s.plan()[item];
    for (const auto& g : groups) {
      if (g[0].label != want.label || g[0].position != want.position) continue;
      for (const LabelledFrame& f : g)
        for (const RecordEvent& e : s.onFrame(f.frame))
          if (e.kind == RecordEventKind::kAccepted) {
            file.append(e);
            return;
          }
    }
    FAIL() << "the recording of '" << want.label << "' at '" << want.position
           << "' was never accepted";
  };

  std::size_t first_session_bytes = 0;
  {
    RecordingFile file(path, "p07", {"test session"});
    EXPECT_FALSE(file.recovery().existed);
    PostureSession s(config(), file.counts());
    s.begin();
    play(s, file, 0);
    play(s, file, 1);
    EXPECT_EQ(file.appendedBlocks(), 2u);
    first_session_bytes = std::filesystem::file_size(path);
  }
  // The power fails while the third block is being written: part of it reached the disk.
  {
    std::string rows = "#@block-begin static subject=p07 label=2\n";
    rows += formatFrameRow(groups[2][0]) + "\n" + formatFrameRow(groups[2][1]).substr(0, 300);
    std::ofstream(path, std::ios::app | std::ios::binary) << rows;
  }
  {
    RecordingFile file(path, "p07", {"test session"});
    EXPECT_NE(file.recovery().message.find("never ended"), std::string::npos)
        << file.recovery().message;
    EXPECT_EQ(std::filesystem::file_size(path), first_session_bytes)
        << "exactly the torn tail is removed";
    EXPECT_EQ(file.framesInFile(), 240u);
    PostureSession s(config(), file.counts());
    EXPECT_EQ(s.itemsAlreadyDone(), 2u);
    ASSERT_EQ(s.plan().size(), 2u);
    EXPECT_EQ(s.plan()[0].label, "2");
    EXPECT_EQ(s.plan()[0].position, "centre");
    s.begin();
    play(s, file, 0);
    play(s, file, 1);
    EXPECT_TRUE(s.finished());
  }

  FrameFileReadResult r = readFrameFile(path);
  EXPECT_TRUE(r.errors.empty()) << ::testing::PrintToString(r.errors);
  ASSERT_EQ(r.frames.size(), 480u);
  std::map<std::pair<std::string, std::string>, int> per_block;
  for (const auto& f : r.frames) {
    EXPECT_EQ(f.subject, "p07");
    EXPECT_EQ(f.sample, 0);
    ++per_block[{f.label, f.position}];
  }
  EXPECT_EQ(per_block.size(), 4u);
  for (const auto& [key, n] : per_block) EXPECT_EQ(n, 120) << key.first << " at " << key.second;

  PostureDatasetReport report;
  const PostureDataset data = buildPostureDataset(r.frames, {}, {}, &report);
  EXPECT_EQ(data.class_names, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(report.groups, 4u);
  EXPECT_GE(data.size(), 4u * 6u) << report.summary();
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(RecordingFile, RefusesAFileTheToolsCannotRead) {
  const std::string path = tempPath("unreadable");
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << "subject,label\np01,3\n";
  EXPECT_THROW(RecordingFile(path, "p01", {}), FrameFileError);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}
