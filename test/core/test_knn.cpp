// k-NN (knn_classifier.h) against hand-worked examples: votes, the deterministic tie rules,
// GRT-style confidence, the leave-one-out null-rejection thresholds; save/load round trip
// and corrupt model files failing with "<file>:<line>: why".
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/knn_classifier.h"
#include "sign_hand/classify/model_file.h"
#include "sign_hand/data/posture_dataset.h"
#include "test_model_text.h"
#include "test_svm_synthetic.h"
#include "test_util.h"

using namespace sign_hand::core;
using sign_hand::test::lineOf;
using sign_hand::test::readAll;
using sign_hand::test::tempPath;
using sign_hand::test::writeAll;

namespace {

PostureDataset dataset(int dimension, const std::vector<std::vector<double>>& rows,
                       const std::vector<int>& labels) {
  PostureDataset d;
  d.feature_name = "test_feature";
  d.feature_units = "m";
  d.dimension = dimension;
  d.class_names = {"A", "B"};
  for (std::size_t i = 0; i < rows.size(); ++i) d.add(rows[i].data(), labels[i], "s1");
  return d;
}

// Two 2-D classes:  A = (0,0) (1,0) (0,1)   rows 0..2
//                   B = (3,3) (4,3) (3,4)   rows 3..5
PostureDataset twoSquares() {
  return dataset(2, {{0, 0}, {1, 0}, {0, 1}, {3, 3}, {4, 3}, {3, 4}}, {0, 0, 0, 1, 1, 1});
}

// 1-D: A = 0, 1, 3 and B = 10, 11, 13.
PostureDataset twoLines() {
  return dataset(1, {{0}, {1}, {3}, {10}, {11}, {13}}, {0, 0, 0, 1, 1, 1});
}

// The line of `text` (1-based) that starts with `prefix`.
std::string loadError(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  writeAll(path, text);
  try {
    KnnClassifier::load(path);
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(KnnClassifier, ThreeVotesForTheNearCorner) {
  KnnOptions o;
  o.k = 3;
  KnnClassifier knn(o);
  knn.train(twoSquares());
  // (1,1): A rows at distances sqrt2, 1, 1; B rows at sqrt(8), sqrt(13), sqrt(13) -> 3 A votes.
  const double q[2] = {1, 1};
  const Prediction p = knn.predict(q);
  EXPECT_EQ(p.label, 0);
  EXPECT_DOUBLE_EQ(p.confidence, 1.0);
  EXPECT_DOUBLE_EQ(p.probability[1], 0.0);
  EXPECT_FALSE(p.rejected);
  EXPECT_EQ(knn.predictLabel(q), 0);
}

TEST(KnnClassifier, EqualDistancesKeepTheEarlierRow) {
  KnnOptions o;
  o.k = 3;
  KnnClassifier knn(o);
  knn.train(twoSquares());
  // (2,2): B(3,3) at sqrt2 = 1.414 is nearest; then four rows tie at sqrt5 = 2.236:
  // A(1,0) row 1, A(0,1) row 2, B(4,3) row 4, B(3,4) row 5. The earlier rows 1 and 2 are
  // kept, so the votes are B, A, A: A wins with 2/3, below the default threshold 0.8.
  const double q[2] = {2, 2};
  double distance = 0.0;
  const Prediction p = knn.predictWithDistance(q, &distance);
  EXPECT_EQ(p.label, 0);
  EXPECT_NEAR(p.confidence, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(p.probability[1], 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(p.rejected);
  // Mean distance of A's two neighbours: (sqrt5 + sqrt5) / 2.
  EXPECT_NEAR(distance, std::sqrt(5.0), 1e-12);
  knn.setRejectionThreshold(0.6);
  EXPECT_FALSE(knn.predict(q).rejected);
}

TEST(KnnClassifier, VoteTieGoesToTheNearerClass) {
  KnnOptions o;
  o.k = 2;
  KnnClassifier knn(o);
  knn.train(twoSquares());
  // (2,2), k = 2: B(3,3) at 1.414 and A(1,0) at 2.236: one vote each; B's summed distance
  // is smaller, so B wins with probability 0.5.
  const double q[2] = {2, 2};
  const Prediction p = knn.predict(q);
  EXPECT_EQ(p.label, 1);
  EXPECT_DOUBLE_EQ(p.confidence, 0.5);
  EXPECT_DOUBLE_EQ(p.probability[0], 0.5);
}

TEST(KnnClassifier, NullRejectionByLeaveOneOutDistance) {
  KnnOptions o;
  o.k = 1;
  o.null_rejection = true;
  o.null_coeff = 1.0;
  o.rejection_threshold = 0.0;
  KnnClassifier knn(o);
  knn.train(twoLines());
  // Leave-one-out nearest distances of A: 0 -> 1 (1), 1 -> 0 (1), 3 -> 1 (2):
  // mu = 4/3, sigma = sqrt(((1/3)^2 * 2 + (2/3)^2) / 2) = sqrt(1/3); threshold
  // mu + 1 * sigma = 1.33333 + 0.57735 = 1.91068. B is the same shape.
  const double expected = 4.0 / 3.0 + std::sqrt(1.0 / 3.0);
  ASSERT_EQ(knn.nullThresholds().size(), 2u);
  EXPECT_NEAR(knn.nullThresholds()[0], expected, 1e-12);
  EXPECT_NEAR(knn.nullThresholds()[1], expected, 1e-12);
  const double near[1] = {4.9};  // 1.9 from row 3: accepted
  const double far[1] = {4.95};  // 1.95: beyond 1.9107, rejected (still labelled A)
  EXPECT_FALSE(knn.predict(near).rejected);
  const Prediction p = knn.predict(far);
  EXPECT_TRUE(p.rejected);
  EXPECT_EQ(p.label, 0);
  EXPECT_DOUBLE_EQ(p.confidence, 1.0);
  // Coefficient 0: the threshold is mu = 4/3 and 1.9 is rejected too.
  knn.setNullRejection(true, 0.0);
  EXPECT_NEAR(knn.nullThresholds()[0], 4.0 / 3.0, 1e-12);
  EXPECT_TRUE(knn.predict(near).rejected);
  knn.setNullRejection(false, 0.0);
  EXPECT_FALSE(knn.predict(far).rejected);
  // Switched on after training without it: the statistics are computed then.
  o.null_rejection = false;
  KnnClassifier later(o);
  later.train(twoLines());
  later.setNullRejection(true, 1.0);
  EXPECT_NEAR(later.nullThresholds()[1], expected, 1e-12);
  EXPECT_THROW(later.setNullRejection(true, -1.0), std::invalid_argument);
}

TEST(KnnClassifier, ScalingEqualisesDimensions) {
  // A = (0, 0), B = (1, 10); query (0.9, 4).
  // Unscaled: to A sqrt(0.81 + 16) = 4.10, to B sqrt(0.01 + 36) = 6.00 -> A.
  // Scaled to [-1, 1] (min 0,0, max 1,10): A (-1,-1), B (1,1), query (0.8, -0.2):
  // to A sqrt(3.24 + 0.64) = 1.97, to B sqrt(0.04 + 1.44) = 1.22 -> B.
  const PostureDataset d = dataset(2, {{0, 0}, {1, 10}}, {0, 1});
  const double q[2] = {0.9, 4};
  KnnOptions o;
  o.k = 1;
  KnnClassifier plain(o);
  plain.train(d);
  EXPECT_EQ(plain.predictLabel(q), 0);
  o.scaling = true;
  KnnClassifier scaled(o);
  scaled.train(d);
  EXPECT_EQ(scaled.predictLabel(q), 1);
  double distance = 0.0;
  scaled.predictWithDistance(q, &distance);
  EXPECT_NEAR(distance, std::sqrt(0.04 + 1.44), 1e-12);
}

TEST(KnnClassifier, NonFiniteFeaturesAreRejected) {
  KnnClassifier knn;
  knn.train(test::syntheticDataset(3, 10, 0.1, 5));
  std::vector<double> q(9, 0.05);
  q[4] = std::nan("");
  const Prediction p = knn.predict(q.data());
  EXPECT_EQ(p.label, -1);
  EXPECT_TRUE(p.rejected);
  EXPECT_EQ(knn.predictLabel(q.data()), -1);
}

TEST(KnnClassifier, RecognisesSeparableClusters) {
  KnnClassifier knn;  // k = 10, GRT's default
  EXPECT_EQ(knn.options().k, 10);
  const PostureDataset train = test::syntheticDataset(5, 30, 0.1, 11);
  const PostureDataset test = test::syntheticDataset(5, 10, 0.1, 11);
  knn.train(train);
  int right = 0;
  for (std::size_t i = 0; i < test.size(); ++i)
    right += knn.predictLabel(test.row(i)) == test.labels[i];
  EXPECT_EQ(right, static_cast<int>(test.size()));
}

TEST(KnnClassifier, UnusableOptionsAndDataAreRefused) {
  KnnOptions o;
  o.k = 0;
  EXPECT_THROW(KnnClassifier{o}, std::invalid_argument);
  o.k = kKnnMaxK + 1;
  EXPECT_THROW(KnnClassifier{o}, std::invalid_argument);
  o.k = 7;
  KnnClassifier knn(o);
  EXPECT_THROW(knn.train(twoSquares()), std::invalid_argument);  // 6 rows < k
  PostureDataset empty;
  EXPECT_THROW(KnnClassifier().train(empty), std::invalid_argument);
}

TEST(KnnClassifier, SaveLoadPredictsIdentically) {
  for (bool scaling : {false, true}) {
    KnnOptions o;
    o.k = 5;
    o.scaling = scaling;
    o.null_rejection = true;
    o.null_coeff = 2.5;
    o.rejection_threshold = 0.6;
    KnnClassifier knn(o);
    const PostureDataset train = test::syntheticDataset(4, 20, 0.5, 3);
    knn.train(train);
    const std::string path = tempPath(scaling ? "scaled.model" : "plain.model");
    knn.save(path);
    const std::unique_ptr<PostureClassifier> loaded = loadPostureClassifier(path);
    ASSERT_EQ(loaded->type(), "knn");
    EXPECT_EQ(loaded->classNames(), knn.classNames());
    EXPECT_EQ(loaded->featureName(), "thesis_distances_9d");
    EXPECT_DOUBLE_EQ(loaded->rejectionThreshold(), 0.6);
    const auto* k = dynamic_cast<const KnnClassifier*>(loaded.get());
    ASSERT_NE(k, nullptr);
    EXPECT_EQ(k->nullThresholds(), knn.nullThresholds());
    EXPECT_EQ(k->options().scaling, scaling);
    const PostureDataset queries = test::syntheticDataset(4, 25, 0.8, 4);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const Prediction a = knn.predict(queries.row(i)), b = loaded->predict(queries.row(i));
      EXPECT_EQ(a.label, b.label);
      EXPECT_EQ(a.confidence, b.confidence);
      EXPECT_EQ(a.rejected, b.rejected);
    }
  }
}

TEST(KnnClassifier, CorruptModelFilesNameFileAndLine) {
  KnnOptions o;
  o.k = 3;
  KnnClassifier knn(o);
  knn.train(twoSquares());
  const std::string path = tempPath("good.model");
  knn.save(path);
  const std::string text = readAll(path);
  ASSERT_EQ(loadError("good2.model", text), "");

  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return sign_hand::test::resealedModel(t.replace(at, from.size(), to));
  };
  const std::string p = tempPath("bad.model");
  const int k_line = lineOf(text, "k 3");
  EXPECT_EQ(loadError("bad.model", replaced("k 3\n", "k 0\n")),
            p + ":" + std::to_string(k_line) + ": [knn] 'k' = 0 is outside [1, 128]");
  // A training row with a missing value: the row's own line.
  const int row_line = lineOf(text, "1 4 3");
  EXPECT_EQ(loadError("bad.model", replaced("1 4 3\n", "1 4\n")),
            p + ":" + std::to_string(row_line) +
                ": [rows] row needs a class index and 2 values, has 2 words");
  EXPECT_EQ(loadError("bad.model", replaced("1 4 3\n", "1 4 nan\n")),
            p + ":" + std::to_string(row_line) + ": [rows] value 2 'nan' is not a finite number");
  EXPECT_EQ(loadError("bad.model", replaced("1 4 3\n", "2 4 3\n")),
            p + ":" + std::to_string(row_line) + ": [rows] class index '2' is not in 0..1");
  // Truncated: the [end] line missing.
  EXPECT_NE(loadError("bad.model", text.substr(0, text.rfind("[end]"))).find("truncated"),
            std::string::npos);
  // A sample count that disagrees with the rows.
  const int rows_line = lineOf(text, "[rows]");
  EXPECT_EQ(loadError("bad.model", replaced("samples 6", "samples 7")),
            p + ":" + std::to_string(rows_line) + ": [rows] holds 6 rows, expected 7");
  // Every row relabelled to class 0: class B could never be predicted.
  std::string one_class = text;
  for (const char* row : {"1 3 3\n", "1 4 3\n", "1 3 4\n"})
    one_class.replace(one_class.find(row), 1, "0");
  EXPECT_EQ(loadError("bad.model", sign_hand::test::resealedModel(one_class)),
            p + ":" + std::to_string(rows_line) + ": [rows] no training row for class B");
}

TEST(ClassifierFactory, BuildsEachClassifierAndRefusesUnknownParameters) {
  EXPECT_EQ(makePostureClassifier("svm")->type(), "svm_linear_ovo");
  EXPECT_EQ(makePostureClassifier("anbc")->type(), "anbc");
  const auto knn = makePostureClassifier("knn", ClassifierParams::parse("k=4,reject=0.5"));
  EXPECT_EQ(knn->type(), "knn");
  EXPECT_EQ(dynamic_cast<const KnnClassifier&>(*knn).options().k, 4);
  EXPECT_DOUBLE_EQ(knn->rejectionThreshold(), 0.5);
  EXPECT_THROW(makePostureClassifier("rbf"), std::invalid_argument);
  EXPECT_THROW(makePostureClassifier("knn", {{"C", "1"}}), std::invalid_argument);
  EXPECT_THROW(makePostureClassifier("knn", {{"k", "two"}}), std::invalid_argument);
  EXPECT_THROW(makePostureClassifier("knn", {{"k", "2.5"}}), std::invalid_argument);
  EXPECT_THROW(makePostureClassifier("svm", {{"kernel", "rbf"}}), std::invalid_argument);
  EXPECT_THROW(ClassifierParams::parse("k"), std::invalid_argument);
  EXPECT_EQ(ClassifierParams::parse("scaling=1,k=5").str(), "k=5,scaling=1");
}
