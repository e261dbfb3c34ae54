// Model files: a saved model loads back predicting identically, and every kind of damage
// (truncation, wrong magic or version, mismatched feature or classes, corrupted numbers, NaN,
// empty files, random bytes) fails with a ModelFileError that names the file and the reason.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/svm_classifier.h"
#include "test_svm_synthetic.h"
#include "test_util.h"

using namespace sign_hand::core;
using sign_hand::test::readAll;
using sign_hand::test::tempPath;
using sign_hand::test::writeAll;

namespace {

// One trained model saved once, shared by the tests (training takes a moment).
class ModelFileTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new PostureDataset(test::syntheticDataset(4, 20, 0.5, 31));
    svm_ = new SvmPostureClassifier();
    svm_->setProvenance({{"train_files", "a.csv b.csv"}, {"block_size", "10"}});
    svm_->train(*data_);
    path_ = tempPath("good.model");
    svm_->save(path_);
    text_ = readAll(path_);
  }
  static void TearDownTestSuite() {
    delete svm_;
    delete data_;
  }

  // Writes `text` to a file, loads it, and returns the error message ("" if it loaded).
  static std::string loadError(const std::string& name, const std::string& text,
                               const ModelExpectation& expect = {}) {
    const std::string path = tempPath(name);
    writeAll(path, text);
    try {
      loadPostureClassifier(path, expect);
    } catch (const ModelFileError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path, 0), 0u) << "message does not start with the file name: " << m;
      return m;
    }
    return "";
  }

  // The text with its [end] line's CRC recomputed: an edit that passes the body CRC, so that
  // the checks behind it (numbers, shapes, consistency) are what the test sees.
  static std::string sealed(const std::string& text) {
    const std::size_t end = text.rfind("\n[end]");
    EXPECT_NE(end, std::string::npos);
    char crc[9];
    std::snprintf(
        crc, sizeof crc, "%08x",
        static_cast<unsigned>(modelFileBodyCrc(std::string_view(text).substr(0, end + 1))));
    return text.substr(0, end + 1) + "[end] crc32 " + crc + "\n";
  }

  // One line replaced, the CRC resealed (see sealed()).
  static std::string replaceLine(const std::string& text, const std::string& prefix,
                                 const std::string& line) {
    const std::size_t at = text.find("\n" + prefix);
    EXPECT_NE(at, std::string::npos) << prefix;
    const std::size_t end = text.find('\n', at + 1);
    return sealed(text.substr(0, at + 1) + line + text.substr(end));
  }

  // The same model as a version 1 file: no CRC on the [end] line.
  static std::string asVersion1(const std::string& text) {
    const std::size_t end = text.rfind("\n[end]");
    return "sign_hand_model 1" + text.substr(text.find('\n'), end + 1 - text.find('\n')) +
           "[end]\n";
  }

  static PostureDataset* data_;
  static SvmPostureClassifier* svm_;
  static std::string path_;
  static std::string text_;
};

PostureDataset* ModelFileTest::data_ = nullptr;
SvmPostureClassifier* ModelFileTest::svm_ = nullptr;
std::string ModelFileTest::path_;
std::string ModelFileTest::text_;

#define EXPECT_ERROR_CONTAINS(message, fragment) \
  EXPECT_NE((message).find(fragment), std::string::npos) << "message: " << (message)

TEST_F(ModelFileTest, RoundTripPredictsIdentically) {
  const std::unique_ptr<SvmPostureClassifier> loaded = SvmPostureClassifier::load(path_);
  EXPECT_EQ(loaded->classNames(), svm_->classNames());
  EXPECT_EQ(loaded->featureName(), svm_->featureName());
  EXPECT_EQ(loaded->featureDimension(), 9);
  EXPECT_EQ(loaded->featureUnits(), "m");
  EXPECT_DOUBLE_EQ(loaded->rejectionThreshold(), 0.8);
  EXPECT_EQ(loaded->trainingSamples(), data_->size());
  EXPECT_EQ(loaded->scaling().min(), svm_->scaling().min());
  EXPECT_EQ(loaded->scaling().max(), svm_->scaling().max());
  ASSERT_EQ(loaded->provenance().size(), 2u);
  for (const auto& q : test::randomQueries(*data_, 500, 32)) {
    const Prediction a = svm_->predict(q.data()), b = loaded->predict(q.data());
    ASSERT_EQ(a.label, b.label);
    for (int c = 0; c < 4; ++c) ASSERT_EQ(a.probability[c], b.probability[c]);  // bit-identical
    EXPECT_EQ(svm_->predictLabel(q.data()), loaded->predictLabel(q.data()));
    const Prediction ref = loaded->predictWithLibsvm(q.data());
    EXPECT_EQ(ref.label, b.label);
  }
  // Saving the loaded model reproduces the file byte for byte.
  const std::string again = tempPath("again.model");
  loaded->save(again);
  EXPECT_EQ(readAll(again), text_);
}

TEST_F(ModelFileTest, GenericLoaderReturnsTheSvm) {
  const std::unique_ptr<PostureClassifier> c =
      loadPostureClassifier(path_, {"thesis_distances_9d", 9, svm_->classNames(), 4});
  EXPECT_EQ(c->type(), "svm_linear_ovo");
  EXPECT_EQ(c->predict(data_->row(0)).label, svm_->predict(data_->row(0)).label);
}

TEST_F(ModelFileTest, MissingAndEmptyFiles) {
  EXPECT_THROW(loadPostureClassifier(tempPath("does_not_exist.model")), ModelFileError);
  EXPECT_THROW(loadPostureClassifier(::testing::TempDir()), ModelFileError);  // a directory
  EXPECT_ERROR_CONTAINS(loadError("empty.model", ""), "empty");
}

TEST_F(ModelFileTest, UnknownModelType) {
  const std::string m = loadError("type.model", replaceLine(text_, "type", "type knn_9d"));
  EXPECT_ERROR_CONTAINS(m, "unknown model type 'knn_9d'");
  EXPECT_ERROR_CONTAINS(m, "svm_linear_ovo");  // names what it knows
}

TEST_F(ModelFileTest, TruncatedFilesAreDetected) {
  // Cut anywhere: inside the header, a section, the libsvm block, or just before [end].
  for (double fraction : {0.05, 0.3, 0.6, 0.9, 0.99}) {
    const std::string cut = text_.substr(0, static_cast<std::size_t>(text_.size() * fraction));
    const std::string m = loadError("truncated.model", cut);
    EXPECT_FALSE(m.empty()) << "loaded a file cut at " << fraction;
  }
  const std::string no_end = text_.substr(0, text_.rfind("[end]"));
  EXPECT_ERROR_CONTAINS(loadError("no_end.model", no_end), "truncated");
}

TEST_F(ModelFileTest, BadMagicAndVersion) {
  EXPECT_ERROR_CONTAINS(loadError("magic.model", "grt_model 1" + text_.substr(text_.find('\n'))),
                        "not a sign_hand model");
  const std::string v3 = "sign_hand_model 3" + text_.substr(text_.find('\n'));
  const std::string m = loadError("version.model", v3);
  EXPECT_ERROR_CONTAINS(m, "unsupported model file version 3");
  EXPECT_ERROR_CONTAINS(m, ":1:");  // line number
  EXPECT_ERROR_CONTAINS(
      loadError("version_x.model", "sign_hand_model one" + text_.substr(text_.find('\n'))),
      "not an integer");
}

TEST_F(ModelFileTest, MissingSection) {
  const std::size_t a = text_.find("[rejection]");
  const std::size_t b = text_.find("[training]");
  EXPECT_ERROR_CONTAINS(
      loadError("no_rejection.model", sealed(text_.substr(0, a) + text_.substr(b))),
      "missing section [rejection]");
}

TEST_F(ModelFileTest, FeatureAndClassMismatch) {
  EXPECT_ERROR_CONTAINS(loadError("feat.model", text_, {"scaled_distances_9d", 0, {}, 0}),
                        "expected 'scaled_distances_9d'");
  EXPECT_ERROR_CONTAINS(loadError("dim.model", text_, {"", 12, {}, 0}), "expected 12");
  EXPECT_ERROR_CONTAINS(loadError("count.model", text_, {"", 0, {}, 19}), "expected 19");
  EXPECT_ERROR_CONTAINS(loadError("names.model", text_, {"", 0, {"c0", "c1", "c2", "x"}, 0}),
                        "classes differ");
  // Internally inconsistent files.
  EXPECT_ERROR_CONTAINS(
      loadError("dim_inner.model", replaceLine(text_, "dimension", "dimension 8")),
      "needs 8 values");
  EXPECT_ERROR_CONTAINS(loadError("count_inner.model", replaceLine(text_, "count", "count 5")),
                        "count is 5");
  const std::string m =
      loadError("names_inner.model",
                replaceLine(replaceLine(text_, "count", "count 3"), "names", "names c0 c1 c2"));
  EXPECT_ERROR_CONTAINS(m, "nr_class");
}

TEST_F(ModelFileTest, CorruptedAndNonFiniteNumbers) {
  std::string m = loadError("garbage.model", replaceLine(text_, "threshold", "threshold 0.8x"));
  EXPECT_ERROR_CONTAINS(m, "not a finite number");
  EXPECT_ERROR_CONTAINS(m, "[rejection]");
  EXPECT_ERROR_CONTAINS(loadError("nan.model", replaceLine(text_, "threshold", "threshold nan")),
                        "not a finite number");
  EXPECT_ERROR_CONTAINS(loadError("inf.model", replaceLine(text_, "C ", "C inf")),
                        "not a finite number");
  EXPECT_ERROR_CONTAINS(loadError("range.model", replaceLine(text_, "threshold", "threshold 1.5")),
                        "within [0, 1]");

  // Inside the libsvm block: a rho value, a support vector coefficient, a feature index.
  std::string rho = text_;
  const std::size_t r = rho.find("\nrho ") + 5;
  rho.replace(r, rho.find(' ', r) - r, "nan");
  EXPECT_ERROR_CONTAINS(loadError("rho.model", sealed(rho)), "[libsvm]");
  const std::size_t sv = text_.find("\nSV\n") + 4;
  std::string bad_coef = text_;
  bad_coef.replace(sv, bad_coef.find(' ', sv) - sv, "1.0e");
  m = loadError("coef.model", sealed(bad_coef));
  EXPECT_ERROR_CONTAINS(m, "coefficient");
  std::string bad_index = text_;
  const std::size_t colon = bad_index.find("1:", sv);
  bad_index.replace(colon, 2, "99:");
  EXPECT_ERROR_CONTAINS(loadError("index.model", sealed(bad_index)), "index 99");
  std::string bad_scale = text_;
  bad_scale = replaceLine(bad_scale, "min", "min 1 2 3 4 5 6 7 8 9");
  EXPECT_ERROR_CONTAINS(loadError("minmax.model", bad_scale), "max < min");
}

TEST_F(ModelFileTest, BodyCrcRefusesAnyChangedByte) {
  // Issue 15: without a checksum about 10 % of random mutations loaded as another model. A
  // changed digit in a support vector coefficient now fails at the [end] line, naming it.
  ASSERT_NE(text_.find("\n[end] crc32 "), std::string::npos) << "the writer seals the body";
  const int end_line = static_cast<int>(std::count(text_.begin(), text_.end(), '\n'));
  const std::size_t sv = text_.find("\nSV\n") + 4;
  std::string t = text_;
  const std::size_t digit = t.find_first_of("123456789", sv);
  t[digit] = t[digit] == '9' ? '8' : static_cast<char>(t[digit] + 1);
  std::string m = loadError("crc.model", t);
  EXPECT_ERROR_CONTAINS(m, ":" + std::to_string(end_line) + ": body CRC mismatch");
  // A version 2 file whose [end] lost its CRC, and a malformed CRC word.
  const std::string bare = text_.substr(0, text_.rfind("[end]")) + "[end]\n";
  EXPECT_ERROR_CONTAINS(loadError("bare.model", bare), "has no body CRC");
  const std::string bad_word = text_.substr(0, text_.rfind("[end]")) + "[end] crc32 12x45678\n";
  EXPECT_ERROR_CONTAINS(loadError("word.model", bad_word), "8 hex digits");
  // A damaged version digit does not switch the check off: a version 1 header over a sealed
  // body still has its CRC checked (and fails, since the header is part of the body).
  const std::string v1_header = "sign_hand_model 1" + text_.substr(text_.find('\n'));
  EXPECT_ERROR_CONTAINS(loadError("v1_header.model", v1_header), "body CRC mismatch");
}

TEST_F(ModelFileTest, Version1FilesLoadWithANote) {
  // The models shipped before version 2 have a bare [end]: they load, predicting as before,
  // and the reader says once per load that they are unchecked.
  std::vector<std::string> notes;
  const ModelFileNoteSink old =
      setModelFileNoteSink([&notes](const std::string& n) { notes.push_back(n); });
  const std::string path = tempPath("v1.model");
  writeAll(path, asVersion1(text_));
  const std::unique_ptr<PostureClassifier> c = loadPostureClassifier(path);
  const ModelFileReader r = ModelFileReader::read(path, {"libsvm"});
  EXPECT_EQ(r.version(), 1);
  EXPECT_FALSE(r.checksummed());
  EXPECT_TRUE(ModelFileReader::read(path_, {"libsvm"}).checksummed());
  setModelFileNoteSink(old);
  EXPECT_EQ(c->predict(data_->row(0)).label, svm_->predict(data_->row(0)).label);
  ASSERT_EQ(notes.size(), 2u);  // the two reads of the version 1 file, none for version 2
  EXPECT_EQ(notes[0].rfind(path + ": model file version 1 has no body CRC", 0), 0u) << notes[0];
  // The shipped models load whichever version they are (retraining gives them the CRC).
  for (const char* name : {"hri_digits", "rri_letters"}) {
    const std::string shipped =
        std::string(SIGN_HAND_SOURCE_DIR) + "/config/models/" + name + ".model";
    EXPECT_NO_THROW(ModelFileReader::read(shipped, {"libsvm"})) << shipped;
  }
}

TEST_F(ModelFileTest, RandomBytesNeverCrash) {
  std::mt19937 rng(33);
  for (int trial = 0; trial < 200; ++trial) {
    std::string bytes(1 + rng() % 2000, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
    if (trial % 2) bytes = text_.substr(0, rng() % text_.size()) + bytes;  // a plausible start
    EXPECT_FALSE(loadError("random.model", bytes).empty()) << "trial " << trial;
  }
  // Single-byte corruptions of a good file: must either load or fail cleanly.
  for (int trial = 0; trial < 300; ++trial) {
    std::string t = text_;
    t[rng() % t.size()] = static_cast<char>(rng() & 0xff);
    loadError("flip.model", t);
  }
}

TEST(ModelFileFormat, NumbersRoundTripExactly) {
  for (double v : {0.1, -1.0 / 3.0, 1e-300, 6.02214076e23, 0.0, -0.0}) {
    double back = 1.0;
    ASSERT_TRUE(parseModelNumber(formatModelNumber(v), &back));
    EXPECT_EQ(back, v);
  }
  double x = 0;
  EXPECT_FALSE(parseModelNumber("nan", &x));
  EXPECT_FALSE(parseModelNumber("inf", &x));
  EXPECT_FALSE(parseModelNumber("1.5.2", &x));
  EXPECT_FALSE(parseModelNumber("", &x));
  EXPECT_TRUE(parseModelNumber("+2.5e+01", &x));
  EXPECT_EQ(x, 25.0);
}

TEST(ModelFileFormat, DuplicateKeysAndStrayEntriesAreErrors) {
  const std::string path = tempPath("dup.model");
  writeAll(path, "sign_hand_model 1\n[a]\nk 1\nk 2\n[end]\n");
  try {
    ModelFileReader::read(path, {});
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  writeAll(path, "sign_hand_model 1\nk 1\n[end]\n");
  EXPECT_THROW(ModelFileReader::read(path, {}), ModelFileError);
  writeAll(path, "sign_hand_model 1\n[a]\n[a]\n[end]\n");
  EXPECT_THROW(ModelFileReader::read(path, {}), ModelFileError);
  writeAll(path, "sign_hand_model 1\n[raw]\nlines 3\nx\n[end]\n");
  EXPECT_THROW(ModelFileReader::read(path, {"raw"}), ModelFileError);
  writeAll(path, "sign_hand_model 1\n[a]\nk 1\n[end]\nmore\n");
  EXPECT_THROW(ModelFileReader::read(path, {}), ModelFileError);
}

}  // namespace

TEST(ModelFileRead, OnlyRegularFilesAreOpenedAndSizesAreReal) {
  // Issue 15: a FIFO as ~model_path blocked classifier_node in open(); a directory was "a file
  // of 9223372036854775807 bytes". Both are refused before any open, with what they are.
  const std::string dir =
      ::testing::TempDir() + "sign_hand_model_dir_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0700), 0);
  const std::string fifo = dir + "/model.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto messageOf = [](const std::string& path) {
    try {
      ModelFileReader::read(path, {});
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string on_dir = messageOf(dir);
  const std::string on_fifo = messageOf(fifo);  // returns at once: nothing opened the FIFO
  const std::string on_missing = messageOf(dir + "/none.model");
  ::unlink(fifo.c_str());
  ::rmdir(dir.c_str());
  EXPECT_NE(on_dir.find(dir + ": is a directory, not a file"), std::string::npos) << on_dir;
  EXPECT_EQ(on_dir.find("bytes"), std::string::npos) << on_dir;
  EXPECT_NE(on_fifo.find("is a FIFO (named pipe), not a file"), std::string::npos) << on_fifo;
  EXPECT_NE(on_missing.find("does not exist"), std::string::npos) << on_missing;
}
