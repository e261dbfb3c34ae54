// Mutation fuzzing of the file readers (issue 15 item 7): the model-file, frame-file and GRT
// readers each read 10,000 mutated copies of a valid file - bit flips, random bytes, cuts,
// inserted and deleted runs, duplicated lines, swapped and rewritten numbers. Each read must
// either succeed or throw the reader's own error type: no crash (ASan/UBSan with
// scripts/check_sanitizers.sh), no hang, no other exception. For model files, the body CRC
// must also refuse at least 99 % of the mutations that change a number in the body.
//
// Seeded and bounded: SIGN_HAND_FUZZ_SEED (default 15) and SIGN_HAND_FUZZ_ITERATIONS (default
// 10000 per reader) choose the run; a failure prints the seed, the iteration and the mutation,
// and keeps the offending file for replay.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/svm_classifier.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/grt_file.h"
#include "test_svm_synthetic.h"
#include "test_util.h"

using namespace sign_hand::core;
using sign_hand::test::readAll;
using sign_hand::test::tempPath;
using sign_hand::test::writeAll;

namespace {

unsigned envNumber(const char* name, unsigned fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<unsigned>(std::strtoul(v, nullptr, 10)) : fallback;
}

// The mutated files are written and read 50,000 times: in memory (/dev/shm) where there is
// one, since on a loaded disk the writes, not the readers, would set the test's duration.
std::string scratchPath(const std::string& name) {
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm/" : "";
  if (dir.empty()) return tempPath(name);
  return dir + "sign_hand_fuzz_" + std::to_string(::getpid()) + "_" + name;
}

const unsigned kSeed = envNumber("SIGN_HAND_FUZZ_SEED", 15);
const int kIterations = static_cast<int>(envNumber("SIGN_HAND_FUZZ_ITERATIONS", 10000));

// [begin, end) of every number-like token (digits with sign, point, exponent) in text[0, limit).
std::vector<std::pair<std::size_t, std::size_t>> numberTokens(const std::string& text,
                                                              std::size_t limit) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i < limit) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      std::size_t b = i;
      if (b > 0 && (text[b - 1] == '-' || text[b - 1] == '.')) --b;
      std::size_t e = i;
      while (e < limit && (std::isdigit(static_cast<unsigned char>(text[e])) || text[e] == '.' ||
                           text[e] == 'e' || text[e] == 'E' ||
                           ((text[e] == '-' || text[e] == '+') && (text[e - 1] == 'e'))))
        ++e;
      out.emplace_back(b, e);
      i = e;
    } else {
      ++i;
    }
  }
  return out;
}

struct Mutation {
  std::string text;
  std::string what;             // for the failure message
  bool changes_number = false;  // a number in the body now reads differently
};

// One mutation of `text`. Number mutations stay inside [0, body_end) (the part the model CRC
// covers; body_end = size for files without one).
class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  Mutation operator()(const std::string& text, std::size_t body_end) {
    Mutation m{text, "", false};
    const std::size_t n = text.size();
    switch (pick(9)) {
      case 0: {  // one bit flipped
        const std::size_t at = pick(n);
        m.text[at] = static_cast<char>(m.text[at] ^ (1 << pick(8)));
        m.what = "bit flip at " + std::to_string(at);
        break;
      }
      case 1: {  // one byte set to anything
        const std::size_t at = pick(n);
        m.text[at] = static_cast<char>(pick(256));
        m.what = "byte set at " + std::to_string(at);
        break;
      }
      case 2: {  // cut anywhere
        const std::size_t at = pick(n);
        m.text.resize(at);
        m.what = "truncated to " + std::to_string(at);
        break;
      }
      case 3: {  // a run of random bytes inserted
        const std::size_t at = pick(n + 1);
        std::string run(1 + pick(16), '\0');
        for (char& c : run)
          c = static_cast<char>(pick(4) ? "0123456789.-e \t\n#[]"[pick(20)] : pick(256));
        m.text.insert(at, run);
        m.what = "inserted " + std::to_string(run.size()) + " bytes at " + std::to_string(at);
        break;
      }
      case 4: {  // a run deleted
        const std::size_t at = pick(n);
        const std::size_t len = 1 + pick(std::min<std::size_t>(64, n - at));
        m.text.erase(at, len);
        m.what = "deleted " + std::to_string(len) + " bytes at " + std::to_string(at);
        break;
      }
      case 5: {  // a whole line duplicated
        const std::size_t a = text.rfind('\n', pick(n));
        const std::size_t b = a == std::string::npos ? 0 : a + 1;
        const std::size_t e = std::min(text.find('\n', b), n - 1);
        m.text.insert(b, text.substr(b, e + 1 - b));
        m.what = "line at " + std::to_string(b) + " duplicated";
        break;
      }
      case 6:
      case 7: {  // one number rewritten: a digit changed, or an extreme or odd value
        const auto tokens = numberTokens(text, body_end);
        if (tokens.empty()) break;
        const auto [b, e] = tokens[pick(tokens.size())];
        std::string word = text.substr(b, e - b);
        static const char* kOdd[] = {"nan", "inf",   "-inf", "1e308", "-1e308", "1e-320",
                                     "-0",  "99999", "-1",   "0",     "1e",     "0x10"};
        std::string repl;
        if (pick(2)) {
          repl = kOdd[pick(std::size(kOdd))];
        } else {
          repl = word;
          std::vector<std::size_t> digits;
          for (std::size_t i = 0; i < repl.size(); ++i)
            if (std::isdigit(static_cast<unsigned char>(repl[i]))) digits.push_back(i);
          const std::size_t d = digits[pick(digits.size())];
          repl[d] = static_cast<char>('0' + (repl[d] - '0' + 1 + pick(9)) % 10);
        }
        m.text.replace(b, e - b, repl);
        m.changes_number = repl != word;
        m.what = "number '" + word + "' at " + std::to_string(b) + " -> '" + repl + "'";
        break;
      }
      case 8: {  // two numbers swapped
        const auto tokens = numberTokens(text, body_end);
        if (tokens.size() < 2) break;
        std::size_t i = pick(tokens.size()), j = pick(tokens.size());
        if (i == j) break;
        if (i > j) std::swap(i, j);
        const auto [bi, ei] = tokens[i];
        const auto [bj, ej] = tokens[j];
        const std::string wi = text.substr(bi, ei - bi), wj = text.substr(bj, ej - bj);
        m.text.replace(bj, ej - bj, wi);  // the later one first: the earlier offsets stay valid
        m.text.replace(bi, ei - bi, wj);
        m.changes_number = wi != wj;
        m.what = "numbers '" + wi + "' and '" + wj + "' swapped";
        break;
      }
    }
    if (m.what.empty()) m.what = "unchanged";
    return m;
  }

 private:
  std::size_t pick(std::size_t n) { return n ? rng_() % n : 0; }
  std::mt19937 rng_;
};

struct FuzzCounts {
  int loaded = 0;
  int refused = 0;
  int number_changes = 0;         // mutations that changed a number in the body
  int number_changes_loaded = 0;  // ... and still loaded
};

// Runs the mutations of `valid` through `read`: `Error` is the only exception allowed.
template <typename Error>
FuzzCounts fuzz(const std::string& name, const std::string& valid, std::size_t body_end,
                unsigned seed, const std::function<void(const std::string&)>& read) {
  Mutator mutate(seed);
  FuzzCounts counts;
  const std::string path = scratchPath(name);
  for (int i = 0; i < kIterations; ++i) {
    const Mutation m = mutate(valid, body_end);
    writeAll(path, m.text);
    bool loaded = false;
    try {
      read(path);
      loaded = true;
    } catch (const Error&) {
    } catch (const std::exception& e) {
      const std::string keep = tempPath("fuzz_" + name + "_failing");
      writeAll(keep, m.text);
      ADD_FAILURE() << name << ": seed " << seed << " iteration " << i << " (" << m.what
                    << "): not a typed error: " << e.what() << " (file kept: " << keep << ")";
      continue;
    }
    (loaded ? counts.loaded : counts.refused)++;
    if (m.changes_number) {
      ++counts.number_changes;
      if (loaded) ++counts.number_changes_loaded;
    }
  }
  std::printf(
      "%s: %d mutations (seed %u): %d loaded, %d refused; %d changed a number in the "
      "body, %d of those loaded\n",
      name.c_str(), kIterations, seed, counts.loaded, counts.refused, counts.number_changes,
      counts.number_changes_loaded);
  return counts;
}

std::string svmModelText() {
  static const std::string text = [] {
    const PostureDataset data = sign_hand::core::test::syntheticDataset(3, 12, 0.5, 17);
    SvmPostureClassifier svm;
    svm.train(data);
    const std::string path = tempPath("fuzz_base.model");
    svm.save(path);
    return readAll(path);
  }();
  return text;
}

void loadModel(const std::string& path) { loadPostureClassifier(path); }

class ReaderFuzz : public ::testing::Test {
 protected:
  void SetUp() override { old_sink_ = setModelFileNoteSink(nullptr); }  // no note per v1 read
  void TearDown() override { setModelFileNoteSink(old_sink_); }
  ModelFileNoteSink old_sink_;
};

}  // namespace

TEST_F(ReaderFuzz, ModelFilesFailTypedAndTheCrcRefusesChangedNumbers) {
  const std::string text = svmModelText();
  const std::size_t body_end = text.rfind("\n[end]") + 1;
  const FuzzCounts c = fuzz<ModelFileError>("model", text, body_end, kSeed, loadModel);
  EXPECT_GT(c.refused, kIterations / 2);
  ASSERT_GT(c.number_changes, kIterations / 10);
  const double refused = 1.0 - double(c.number_changes_loaded) / c.number_changes;
  std::printf("model: the body CRC refused %.2f %% of the number changes\n", 100.0 * refused);
  EXPECT_GE(refused, 0.99);

  // The same mutations of the model as a version 1 file (no CRC): what the CRC buys. Only the
  // checks behind it stand between a changed number and a different model.
  const std::string v1 =
      "sign_hand_model 1" + text.substr(text.find('\n'), body_end - text.find('\n')) + "[end]\n";
  const FuzzCounts u = fuzz<ModelFileError>("model_v1", v1, v1.size() - 6, kSeed, loadModel);
  std::printf("model_v1: without the CRC %.2f %% of the number changes loaded silently\n",
              100.0 * u.number_changes_loaded / std::max(1, u.number_changes));
  EXPECT_GT(u.loaded, 0) << "the version 1 form must load when unmutated";
}

TEST_F(ReaderFuzz, FrameFilesFailTypedOrDropRows) {
  // A whole-file part and a committed appended block (its own CRC-32 on the end line).
  const FrameFileReadResult sample =
      readFrameFile(std::string(SIGN_HAND_SOURCE_DIR) + "/datasets/sample_hri.csv");
  ASSERT_GE(sample.frames.size(), 20u);
  const std::string base = tempPath("fuzz_base.csv");
  writeFrameFile(base, {sample.frames.begin(), sample.frames.begin() + 8}, {"fuzz base"});
  appendFrameFile(base, {sample.frames.begin() + 8, sample.frames.begin() + 14}, {{}, "block"});
  const std::string text = readAll(base);
  ASSERT_EQ(readFrameFile(base).frames.size(), 14u);
  std::size_t rows = 0;
  const FuzzCounts c =
      fuzz<FrameFileError>("frame_file", text, text.size(), kSeed, [&rows](const std::string& p) {
        const FrameFileReadResult r = readFrameFile(p);
        // A bad row is dropped and counted, never returned with a non-finite coordinate.
        for (const LabelledFrame& f : r.frames) {
          ASSERT_TRUE(std::isfinite(f.frame.stamp)) << p;
          ASSERT_TRUE(std::isfinite(f.frame.palm_position.x())) << p;
        }
        rows += r.frames.size();
      });
  EXPECT_GT(c.loaded, 0);
  EXPECT_GT(rows, 0u);
}

TEST_F(ReaderFuzz, GrtFilesFailTyped) {
  GrtClassificationData cls;
  cls.dataset_name = "fuzz";
  cls.info_text = "mutation base";
  cls.dimension = 3;
  cls.classes = {{1, "A"}, {2, "B"}};
  for (int i = 0; i < 8; ++i) {
    cls.labels.push_back(1 + i % 2);
    for (int d = 0; d < 3; ++d) cls.features.push_back(0.01 * (i * 3 + d) - 0.05);
  }
  const std::string cls_path = tempPath("fuzz_base.grt");
  writeGrtClassificationFile(cls_path, cls);
  const std::string cls_text = readAll(cls_path);
  ASSERT_EQ(readGrtClassificationFile(cls_path).size(), 8u);
  const FuzzCounts a =
      fuzz<GrtFileError>("grt_classification", cls_text, cls_text.size(), kSeed,
                         [](const std::string& p) { readGrtClassificationFile(p); });

  GrtTimeSeriesData ts;
  ts.dimension = 2;
  ts.classes = {{1, ""}, {3, ""}};
  for (int s = 0; s < 3; ++s) {
    TimeSeries series(0, 2);
    for (int t = 0; t < 4 + s; ++t) {
      const double v[2] = {0.1 * t, -0.2 * s + 0.05 * t};
      series.append(v);
    }
    ts.labels.push_back(s % 2 ? 3 : 1);
    ts.samples.push_back(series);
  }
  const std::string ts_path = tempPath("fuzz_base_ts.grt");
  writeGrtTimeSeriesFile(ts_path, ts);
  const std::string ts_text = readAll(ts_path);
  ASSERT_EQ(readGrtTimeSeriesFile(ts_path).size(), 3u);
  const FuzzCounts b = fuzz<GrtFileError>("grt_time_series", ts_text, ts_text.size(), kSeed + 1,
                                          [](const std::string& p) { readGrtTimeSeriesFile(p); });
  EXPECT_GT(a.loaded, 0);
  EXPECT_GT(b.loaded, 0);
}
