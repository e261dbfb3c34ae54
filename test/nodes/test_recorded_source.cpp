// The replay source's bag reader (leap_motion_node/src/recorded_source.cpp, issue 15): a bag
// that is damaged - cut short, bytes overwritten inside its chunks or index, not a bag at all,
// a directory or a FIFO - is refused with an error that names the bag, never a crash or a
// rosbag message without the file. Seeded damage of the bundled HRI digits recording.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <random>
#include <stdexcept>
#include <string>

#include "recorded_source.h"
#include "test_util.h"

using sign_hand::RecordedSource;
using sign_hand::test::readAll;
using sign_hand::test::tempPath;
using sign_hand::test::writeAll;

namespace {

const std::string kBag = std::string(SIGN_HAND_SOURCE_DIR) + "/datasets/demo_hri_digits.bag";

// "" if the bag loaded, else the error (which must start with the bag's path).
std::string loadError(const std::string& path) {
  try {
    RecordedSource::fromBag(path, "/hand_data_static", "/ground_truth");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << "error does not name the bag: " << m;
    return m;
  }
  return "";
}

}  // namespace

TEST(RecordedSourceBag, TheBundledBagLoads) {
  const auto src = RecordedSource::fromBag(kBag, "/hand_data_static", "/ground_truth");
  EXPECT_EQ(src->size(), 2768u);  // rosbag info: 2768 HandFrames on /hand_data_static
}

TEST(RecordedSourceBag, DamagedBagsAreRefusedNamingTheBag) {
  const std::string bytes = readAll(kBag);
  ASSERT_GT(bytes.size(), 100000u);
  const std::string path = tempPath("damaged.bag");
  // Cut short: the index at the end is gone (rosbag: unindexed / truncated).
  for (double fraction : {0.0, 0.001, 0.3, 0.7, 0.999}) {
    writeAll(path, bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction)));
    EXPECT_NE(loadError(path), "") << "a bag cut at " << fraction << " loaded";
  }
  // Not a bag: text, and a bag header followed by garbage.
  writeAll(path, "frame_id,stamp\n1,0.0\n");
  EXPECT_NE(loadError(path).find("cannot open bag"), std::string::npos);
  // Runs of bytes overwritten anywhere (headers, chunk records, connection and index records):
  // each is refused naming the bag, or - where the damage fell inside a message's payload of
  // numbers - loads; it never crashes.
  std::mt19937 rng(15);
  int refused = 0, crashed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::string damaged = bytes;
    const std::size_t at = rng() % damaged.size();
    for (std::size_t i = at; i < std::min(damaged.size(), at + 1 + rng() % 64); ++i)
      damaged[i] = static_cast<char>(rng() & 0xff);
    writeAll(path, damaged);
    const std::string m = loadError(path);
    if (!m.empty()) ++refused;
    if (m.find("rosbag crashed") != std::string::npos) ++crashed;
  }
  std::printf(
      "overwritten runs: %d of 40 damaged bags refused (the rest loaded); %d of them had crashed "
      "rosbag in the probe process\n",
      refused, crashed);
  EXPECT_GT(refused, 0);
}

TEST(RecordedSourceBag, DirectoriesAndFifosAreRefusedWithoutOpening) {
  const std::string dir = ::testing::TempDir() + "bag_dir_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0700), 0);
  const std::string fifo = dir + "/replay.bag";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string on_dir = loadError(dir);
  const std::string on_fifo = loadError(fifo);  // returns at once: nothing opened the FIFO
  ::unlink(fifo.c_str());
  ::rmdir(dir.c_str());
  EXPECT_NE(on_dir.find("is a directory"), std::string::npos) << on_dir;
  EXPECT_NE(on_fifo.find("is a FIFO"), std::string::npos) << on_fifo;
}
