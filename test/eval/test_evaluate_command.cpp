#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sign_hand/data/grt_file.h"
#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/evaluate_command.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// Three well separated classes in 2-D (GRT files made elsewhere: no subjects).
PostureDataset blobs(int per_class, double jitter) {
  PostureDataset d;
  d.feature_name = "grt_features";
  d.dimension = 2;
  d.class_names = {"up", "left", "right"};
  const double centre[3][2] = {{0, 1}, {-1, 0}, {1, 0}};
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < per_class; ++i) {
      const double x[2] = {centre[c][0] + jitter * ((i % 5) - 2),
                           centre[c][1] + jitter * ((i % 3) - 1)};
      d.add(x, c, "grt");
    }
  return d;
}

std::string runToText(const EvaluateOptions& o, int* status) {
  FILE* out = std::tmpfile();
  *status = runEvaluate(o, out);
  std::rewind(out);
  std::string text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, out)) > 0) text.append(buf, n);
  std::fclose(out);
  return text;
}

std::vector<std::string> lastLines(const std::string& text, std::size_t count) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  if (lines.size() > count) lines.erase(lines.begin(), lines.end() - count);
  return lines;
}

class EvaluateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/sign_hand_evaluate_test";
    std::remove((dir_ + "/report.md").c_str());
    train_ = ::testing::TempDir() + "/sign_hand_eval_train.grt";
    test_ = ::testing::TempDir() + "/sign_hand_eval_test.grt";
    writeGrtClassificationFile(train_, fromPostureDataset(blobs(30, 0.05)));
    writeGrtClassificationFile(test_, fromPostureDataset(blobs(10, 0.07)));
  }
  std::string dir_, train_, test_;
};

}  // namespace

TEST_F(EvaluateCommand, GrtFilesHoldoutEndsWithTheMachineReadableLines) {
  EvaluateOptions o;
  o.train = {train_};
  o.test = {test_};
  o.classifiers = {"knn"};
  o.params = {{"knn", ClassifierParams{{"k", "3"}}}};
  o.report = dir_ + "/report.md";
  o.figures = dir_ + "/figures";
  int status = -1;
  const std::string text = runToText(o, &status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(lastLines(text, 4),
            (std::vector<std::string>{"accuracy_percent: 100.00", lastLines(text, 3)[0],
                                      "rejected: 0", "n_test: 30"}));
  EXPECT_EQ(lastLines(text, 3)[0].rfind("predict_us_per_sample: ", 0), 0u);
  EXPECT_NE(text.find("GRT classification data, 90 samples of 2 dimensions, 3 classes"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("model: knn (k=3)"), std::string::npos);

  std::ifstream report(o.report);
  std::stringstream md;
  md << report.rdbuf();
  EXPECT_NE(md.str().find("| up | 10 | 100.00 |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("](figures/evaluation_knn_confusion.png)"), std::string::npos)
      << md.str();
  for (const char* png :
       {"/figures/evaluation_knn_confusion.png", "/figures/evaluation_accuracy_time.png"}) {
    std::ifstream f(dir_ + png, std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << png;
  }
}

TEST_F(EvaluateCommand, SeveralClassifiersGiveOneBlockEachAndKFoldPoolsTheFiles) {
  EvaluateOptions o;
  o.train = {train_};
  o.test = {test_};
  o.classifiers = {"svm", "anbc"};
  o.protocol.protocol = Protocol::kKFold;
  o.protocol.folds = 4;
  int status = -1;
  const std::string text = runToText(o, &status);
  EXPECT_EQ(status, 0);
  const std::vector<std::string> tail = lastLines(text, 10);
  EXPECT_EQ(tail[0], "classifier: svm");
  EXPECT_EQ(tail[4], "n_test: 120");  // 90 + 30 pooled, each tested once
  EXPECT_EQ(tail[5], "classifier: anbc");
  EXPECT_EQ(tail[9], "n_test: 120");
  EXPECT_NE(text.find("fold 4/4"), std::string::npos);
}

TEST_F(EvaluateCommand, RefusesWhatCannotWork) {
  EvaluateOptions o;
  o.train = {train_};
  o.test = {test_};
  int status = 0;
  o.classifiers = {"svm", "dtw"};
  EXPECT_THROW(runToText(o, &status), std::invalid_argument);  // static and dynamic mixed
  o.classifiers = {"svm"};
  o.protocol.protocol = Protocol::kLeaveSubjectsOut;
  try {
    runToText(o, &status);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use kfold"), std::string::npos) << e.what();
  }
  o.protocol.protocol = Protocol::kHoldout;
  o.test.clear();
  EXPECT_THROW(runToText(o, &status), std::invalid_argument);
  o.test = {test_};
  o.params = {{"", ClassifierParams{{"nonsense", "1"}}}};
  EXPECT_THROW(runToText(o, &status), std::invalid_argument);
  // A malformed GRT file names the file and line.
  const std::string bad = ::testing::TempDir() + "/sign_hand_eval_bad.grt";
  {
    std::ofstream f(bad);
    f << kGrtClassificationHeader << "\nDatasetName: x\nNumDimensions: two\n";
  }
  o.params.clear();
  o.train = {bad};
  try {
    runToText(o, &status);
    FAIL();
  } catch (const GrtFileError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":"), std::string::npos) << e.what();
  }
}

TEST(EvalData, SelectClassesRelabelsAndAppendPools) {
  PostureDataset d = blobs(2, 0.1);
  d.subjects = {"s1", "s1", "s2", "s2", "s3", "s3"};
  const EvalData e = EvalData::fromPostures(d);
  const EvalData lr = e.selectClasses({"right", "left"});
  EXPECT_EQ(lr.size(), 4u);
  EXPECT_EQ(lr.labels(), (std::vector<int>{1, 1, 0, 0}));
  EXPECT_EQ(lr.subjects, (std::vector<std::string>{"s2", "s2", "s3", "s3"}));
  EXPECT_THROW(e.selectClasses({"down"}), std::invalid_argument);
  const EvalData widened = e.selectClasses({"up", "down"}, true);
  EXPECT_EQ(widened.size(), 2u);
  EXPECT_EQ(widened.classCounts(), (std::vector<std::size_t>{2, 0}));
  EvalData pooled = lr;
  pooled.append(lr);
  EXPECT_EQ(pooled.size(), 8u);
  EXPECT_THROW(pooled.append(e), std::invalid_argument);  // other classes
}

TEST_F(EvaluateCommand, OneFailingClassifierDoesNotLoseTheOthers) {
  EvaluateOptions o;
  o.train = {train_};
  o.test = {test_};
  o.classifiers = {"svm", "knn", "anbc"};
  // k = 100 neighbours: more than the 90 training rows, k-NN refuses to train.
  o.params = {{"knn", ClassifierParams{{"k", "100"}}}};
  int status = -1;
  const std::string text = runToText(o, &status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(text.find("k-NN FAILED: "), std::string::npos) << text;
  const std::vector<std::string> tail = lastLines(text, 12);
  ASSERT_EQ(tail.size(), 12u) << text;
  EXPECT_EQ(tail[0], "classifier: svm");
  EXPECT_EQ(tail[1].rfind("accuracy_percent: ", 0), 0u) << tail[1];
  EXPECT_EQ(tail[5], "classifier: knn");
  EXPECT_EQ(tail[6].rfind("failed: ", 0), 0u) << tail[6];
  EXPECT_EQ(tail[7], "classifier: anbc");
  EXPECT_EQ(tail[8].rfind("accuracy_percent: ", 0), 0u) << tail[8];
  // Every classifier failing is a failure of the run.
  o.classifiers = {"knn"};
  EXPECT_THROW(runToText(o, &status), std::invalid_argument);
}

TEST_F(EvaluateCommand, AClassTooSmallForAnbcIsSkippedByName) {
  // "right" has one training row: ANBC needs two (a variance) and skips it; k-NN keeps it.
  PostureDataset d = blobs(30, 0.05);
  PostureDataset sparse = d;
  sparse.features.clear();
  sparse.labels.clear();
  sparse.subjects.clear();
  bool kept = false;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d.labels[i] == 2 && kept) continue;
    if (d.labels[i] == 2) kept = true;
    sparse.add(d.row(i), d.labels[i], d.subjects[i]);
  }
  writeGrtClassificationFile(train_, fromPostureDataset(sparse));
  EvaluateOptions o;
  o.train = {train_};
  o.test = {test_};
  o.classifiers = {"anbc", "knn"};
  o.params = {{"", ClassifierParams{{"rejection", "thesis"}}},
              {"knn", ClassifierParams{{"k", "1"}}}};
  int status = -1;
  const std::string text = runToText(o, &status);
  EXPECT_EQ(status, 0) << text;
  EXPECT_NE(text.find("anbc: class right skipped: 1 row, anbc needs at least 2"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("FAILED"), std::string::npos) << text;
}
