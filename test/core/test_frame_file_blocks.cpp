// Crash safety of appended frame files (data/frame_file.h): committed blocks, torn last lines,
// blocks never ended, corrupt blocks, recovery, and a writer killed with SIGKILL mid-append.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "sign_hand/data/frame_file.h"
#include "test_record_frames.h"
#include "test_util.h"

using namespace sign_hand::core;

namespace {

std::string tempPath(const std::string& name) {
  const std::string p =
      ::testing::TempDir() + "blocks_" + name + "_" + std::to_string(::getpid()) + ".csv";
  std::remove(p.c_str());
  return p;
}

std::vector<LabelledFrame> block(const std::string& label, int sample, int n,
                                 std::int64_t first_id = 1) {
  std::vector<LabelledFrame> out;
  for (int i = 0; i < n; ++i) {
    LabelledFrame lf;
    lf.frame = test::stillFrame(first_id + i);
    lf.subject = "p01";
    lf.label = label;
    lf.position = "centre";
    lf.sample = sample;
    out.push_back(lf);
  }
  return out;
}

void appendRaw(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::app) << bytes;
}

bool contains(const std::vector<std::string>& messages, const std::string& what) {
  for (const auto& m : messages)
    if (m.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(FrameFileBlocks, AppendWritesOneCommittedBlockPerCall) {
  const std::string path = tempPath("committed");
  FrameAppendOptions o;
  o.comments_if_new = {"recorded by a test"};
  o.note = "static label=3";
  appendFrameFile(path, block("3", 0, 4), o);
  appendFrameFile(path, block("4", 0, 2, 10), o);
  const std::string text = sign_hand::test::readAll(path);
  EXPECT_EQ(text.rfind("# recorded by a test\nsubject,label,", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("\n#@block-begin static label=3\n"), std::string::npos);
  EXPECT_NE(text.find("\n#@block-end rows=4 crc32="), std::string::npos);
  EXPECT_NE(text.find("\n#@block-end rows=2 crc32="), std::string::npos);
  EXPECT_EQ(text.find("# recorded by a test", 1), std::string::npos)
      << "comments only on a new file";
  FrameFileReadResult r = readFrameFile(path);
  EXPECT_EQ(r.frames.size(), 6u);
  EXPECT_EQ(r.rows_dropped, 0u);
  EXPECT_EQ(r.rows_uncommitted, 0u);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_EQ(recoverFrameFile(path).bytes_removed, 0u);
}

TEST(FrameFileBlocks, AppendingToAWholeWrittenFileKeepsItsRows) {
  const std::string path = tempPath("legacy");
  writeFrameFile(path, block("1", 0, 3), {"simulated"});
  const std::string before = sign_hand::test::readAll(path);
  appendFrameFile(path, block("2", 0, 2, 20));
  EXPECT_EQ(sign_hand::test::readAll(path).substr(0, before.size()), before);
  FrameFileReadResult r = readFrameFile(path);
  ASSERT_EQ(r.frames.size(), 5u);
  EXPECT_EQ(r.frames[0].label, "1");
  EXPECT_EQ(r.frames[4].label, "2");
}

TEST(FrameFileBlocks, TornLastLineIsIgnoredWithAWarningAndRecovered) {
  const std::string path = tempPath("torn");
  appendFrameFile(path, block("3", 0, 3));
  const std::string committed = sign_hand::test::readAll(path);
  // A power loss in the middle of the next block's first row.
  const std::string next_row = formatFrameRow(block("4", 0, 1, 50)[0]);
  appendRaw(path, "#@block-begin\n" + next_row.substr(0, next_row.size() / 2));
  FrameFileReadResult r = readFrameFile(path);
  EXPECT_EQ(r.frames.size(), 3u);
  EXPECT_TRUE(r.torn_last_line);
  EXPECT_TRUE(contains(r.errors, "incomplete last line")) << ::testing::PrintToString(r.errors);
  EXPECT_TRUE(contains(r.errors, "never ended")) << ::testing::PrintToString(r.errors);
  // Appending onto a torn line would merge two rows: refused until the file is recovered.
  EXPECT_THROW(appendFrameFile(path, block("5", 0, 1)), FrameFileError);

  const FrameFileRecovery rec = recoverFrameFile(path);
  EXPECT_TRUE(rec.existed);
  EXPECT_EQ(rec.bytes_removed, std::string("#@block-begin\n").size() + next_row.size() / 2);
  EXPECT_NE(rec.message.find("never ended"), std::string::npos) << rec.message;
  EXPECT_EQ(sign_hand::test::readAll(path), committed)
      << "recovery cuts exactly the unacknowledged tail";
  appendFrameFile(path, block("5", 0, 2, 60));
  r = readFrameFile(path);
  EXPECT_EQ(r.frames.size(), 5u);
  EXPECT_TRUE(r.errors.empty()) << ::testing::PrintToString(r.errors);
}

TEST(FrameFileBlocks, BlockWithoutItsEndLineIsNotCommitted) {
  const std::string path = tempPath("unended");
  appendFrameFile(path, block("3", 0, 2));
  // Whole rows reached the disk, the end line did not. Lines: 1 header, 2-5 the first block,
  // 6 the begin of the second.
  std::string rows;
  for (const auto& f : block("4", 0, 3, 40)) rows += formatFrameRow(f) + "\n";
  appendRaw(path, "#@block-begin\n" + rows);
  FrameFileReadResult r = readFrameFile(path);
  EXPECT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.rows_uncommitted, 3u);
  EXPECT_FALSE(r.torn_last_line);
  EXPECT_TRUE(contains(r.errors, ":6: block of 3 rows begun here was never ended"))
      << ::testing::PrintToString(r.errors);
  const FrameFileRecovery rec = recoverFrameFile(path);
  EXPECT_EQ(rec.lines_removed, 4u);
  EXPECT_EQ(readFrameFile(path).frames.size(), 2u);
}

TEST(FrameFileBlocks, CorruptBlockFailsItsChecksum) {
  const std::string path = tempPath("corrupt");
  appendFrameFile(path, block("3", 0, 2));
  appendFrameFile(path, block("4", 0, 2, 10));
  std::string text = sign_hand::test::readAll(path);
  // Same length, different digit, inside the second block's first row.
  const std::size_t at = text.find("\np01,4,centre,0,1") + 16;
  ASSERT_EQ(text[at], '1');
  text[at] = '7';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  FrameFileReadResult r = readFrameFile(path);
  EXPECT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.rows_uncommitted, 2u);
  EXPECT_TRUE(contains(r.errors, "crc32 mismatch")) << ::testing::PrintToString(r.errors);
  EXPECT_EQ(recoverFrameFile(path).bytes_removed, 0u)
      << "a complete block is never cut, even a corrupt one";
}

TEST(FrameFileBlocks, EveryCutPointOfAnAppendReadsAsBeforeOrAfterIt) {
  // A power loss can leave any prefix of the last write on disk.
  const std::string path = tempPath("cuts");
  appendFrameFile(path, block("1", 0, 2));
  appendFrameFile(path, block("2", 0, 3, 10));
  const std::string before = sign_hand::test::readAll(path);
  appendFrameFile(path, block("3", 0, 3, 20));
  const std::string after = sign_hand::test::readAll(path);
  for (std::size_t cut = before.size(); cut <= after.size(); cut += 97) {
    const std::size_t len = std::min(cut, after.size());
    std::ofstream(path, std::ios::binary | std::ios::trunc) << after.substr(0, len);
    FrameFileReadResult r = readFrameFile(path);
    const std::size_t expected = len == after.size() ? 8u : 5u;
    ASSERT_EQ(r.frames.size(), expected) << "cut at byte " << len;
    if (len > before.size() && len < after.size()) {
      EXPECT_FALSE(r.errors.empty()) << "a cut tail is reported";
    }
    recoverFrameFile(path);
    EXPECT_EQ(sign_hand::test::readAll(path), len == after.size() ? after : before)
        << "cut at byte " << len;
  }
}

TEST(FrameFileBlocks, TornHeaderOfANewFileIsRemoved) {
  const std::string path = tempPath("header");
  appendRaw(path, "subject,label,posi");
  const FrameFileRecovery rec = recoverFrameFile(path);
  EXPECT_EQ(rec.bytes_removed, 18u);
  EXPECT_TRUE(sign_hand::test::readAll(path).empty());
  appendFrameFile(path, block("3", 0, 1));
  EXPECT_EQ(readFrameFile(path).frames.size(), 1u);
}

TEST(FrameFileBlocks, MissingFileIsNotCreatedByRecovery) {
  const std::string path = tempPath("missing");
  EXPECT_FALSE(recoverFrameFile(path).existed);
  EXPECT_FALSE(std::ifstream(path).good());
}

// A child appends blocks and reports each one acknowledged (appendFrameFile returned) on a
// pipe; the parent SIGKILLs it, in odd rounds as soon as the file grows past the last
// acknowledged block (the next write() is under way), in even rounds after a delay. Every
// acknowledged block must read back whole, no partial block may be read at all, and recovery
// must make the file appendable again.
TEST(FrameFileBlocks, KillNineKeepsEveryAcknowledgedBlock) {
  constexpr int kRows = 2000;  // ~2.7 MB a block: write() takes a while
  constexpr int kRounds = 6;
  int torn_rounds = 0;
  for (int round = 0; round < kRounds; ++round) {
    const std::string path = tempPath("kill" + std::to_string(round));
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      const std::vector<LabelledFrame> rows = block("5", 0, kRows);
      for (int sample = 0;; ++sample) {
        std::vector<LabelledFrame> b = rows;
        for (auto& f : b) f.sample = sample;
        appendFrameFile(path, b);
        const char ack = 'a';
        if (::write(fds[1], &ack, 1) != 1) ::_exit(2);
      }
    }
    ::close(fds[1]);
    int acked = 0;
    char c;
    while (acked < 1 + round / 2 && ::read(fds[0], &c, 1) == 1) ++acked;
    if (round % 2 == 1) {
      struct stat st {};
      ::stat(path.c_str(), &st);
      const off_t at_ack = st.st_size;
      for (int spin = 0; spin < 20000000 && st.st_size == at_ack; ++spin) ::stat(path.c_str(), &st);
    } else {
      ::usleep(2000 * round);
    }
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    while (::read(fds[0], &c, 1) == 1) ++acked;  // acks written before the kill
    ::close(fds[0]);

    FrameFileReadResult r = readFrameFile(path);
    std::map<int, int> rows_per_sample;
    for (const auto& f : r.frames) ++rows_per_sample[f.sample];
    ASSERT_GE(static_cast<int>(rows_per_sample.size()), acked) << "round " << round;
    int expected_sample = 0;
    for (const auto& [sample, n] : rows_per_sample) {
      EXPECT_EQ(sample, expected_sample++);
      EXPECT_EQ(n, kRows) << "sample " << sample << " is partial";
    }
    EXPECT_EQ(r.rows_dropped, 0u);
    // What the kill interrupted is reported, removed, and the file takes appends again.
    const FrameFileRecovery rec = recoverFrameFile(path);
    if (r.rows_uncommitted > 0 || r.torn_last_line) {
      ++torn_rounds;
      EXPECT_GT(rec.bytes_removed, 0u);
      EXPECT_FALSE(r.errors.empty());
    } else {
      EXPECT_EQ(rec.bytes_removed, 0u);
    }
    appendFrameFile(path, block("6", 0, 1));
    FrameFileReadResult again = readFrameFile(path);
    EXPECT_EQ(again.frames.size(), r.frames.size() + 1);
    EXPECT_TRUE(again.errors.empty()) << ::testing::PrintToString(again.errors);
    std::printf(
        "round %d: %d acknowledged, %zu blocks on disk, %zu bytes of an interrupted append "
        "removed\n",
        round, acked, rows_per_sample.size(), rec.bytes_removed);
    std::remove(path.c_str());
  }
  std::printf("%d of %d kills interrupted a write\n", torn_rounds, kRounds);
}

// The block checksum is the IEEE CRC-32 (zlib's crc32()): files written before the switch to
// zlib must still read. The end line below was computed over rows 7-9 of
// datasets/sample_hri.csv (Python: '%08x' % zlib.crc32(rows)), and the frame-file code before
// zlib accepted it too; a corrupted digit must still be refused.
TEST(FrameFileBlocks, BlockChecksumIsTheIeeeCrc32) {
  std::ifstream in(std::string(SIGN_HAND_SOURCE_DIR) + "/datasets/sample_hri.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 9u);
  std::string rows;
  for (int i = 6; i < 9; ++i) rows += lines[i] + "\n";
  for (const std::string crc : {"42ebf7b3", "42ebf7b4"}) {
    const std::string path = tempPath("ieee_" + crc);
    appendRaw(path, lines[5] + "\n#@block-begin static\n" + rows +
                        "#@block-end rows=3 crc32=" + crc + "\n");
    const FrameFileReadResult r = readFrameFile(path);
    if (crc == std::string("42ebf7b3")) {
      EXPECT_EQ(r.frames.size(), 3u);
      EXPECT_TRUE(r.errors.empty()) << ::testing::PrintToString(r.errors);
    } else {
      EXPECT_EQ(r.frames.size(), 0u);
      EXPECT_TRUE(contains(r.errors, "crc32 mismatch")) << ::testing::PrintToString(r.errors);
    }
    std::remove(path.c_str());
  }
}
