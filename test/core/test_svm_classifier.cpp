// Training the thesis' SVM on small synthetic datasets: it recognises separable classes,
// its probabilities are a distribution, and it flags answers below the rejection threshold.
#include <gtest/gtest.h>
#include <svm.h>

#include <cmath>
#include <limits>

#include "sign_hand/classify/svm_classifier.h"
#include "test_svm_synthetic.h"

using namespace sign_hand::core;

TEST(SvmClassifier, SeparableClassesAreRecognised) {
  const PostureDataset train = test::syntheticDataset(5, 20, 0.05, 11);
  const PostureDataset test = test::syntheticDataset(5, 10, 0.05, 11);  // same centres, new draws
  SvmPostureClassifier svm;
  svm.train(train);
  EXPECT_TRUE(svm.trained());
  EXPECT_EQ(svm.classNames(), train.class_names);
  EXPECT_EQ(svm.featureName(), "thesis_distances_9d");
  EXPECT_EQ(svm.featureDimension(), 9);
  EXPECT_EQ(svm.trainingSamples(), train.size());
  for (std::size_t i = 0; i < test.size(); ++i) {
    const Prediction p = svm.predict(test.row(i));
    EXPECT_EQ(p.label, test.labels[i]) << "row " << i;
    EXPECT_EQ(svm.predictLabel(test.row(i)), test.labels[i]);
    EXPECT_FALSE(p.rejected) << "confidence " << p.confidence;
    EXPECT_GT(p.confidence, 0.8);
  }
}

TEST(SvmClassifier, ProbabilitiesSumToOneAndConfidenceIsTheirMaximum) {
  const PostureDataset data = test::syntheticDataset(4, 25, 0.6, 12);
  SvmPostureClassifier svm;
  svm.train(data);
  for (const auto& q : test::randomQueries(data, 300, 13)) {
    const Prediction p = svm.predict(q.data());
    ASSERT_EQ(p.class_count, 4);
    double sum = 0.0, max = 0.0;
    for (int c = 0; c < p.class_count; ++c) {
      EXPECT_GE(p.probability[c], 0.0);
      sum += p.probability[c];
      max = std::max(max, p.probability[c]);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(p.confidence, max);
    EXPECT_DOUBLE_EQ(p.confidence, p.probability[p.label]);
  }
}

TEST(SvmClassifier, RejectsBelowThreshold) {
  const PostureDataset data = test::syntheticDataset(3, 30, 0.7, 14);
  SvmPostureClassifier svm;
  svm.train(data);
  EXPECT_DOUBLE_EQ(svm.rejectionThreshold(), 0.8);  // thesis default
  int rejected = 0, accepted = 0;
  for (const auto& q : test::randomQueries(data, 500, 15)) {
    const Prediction p = svm.predict(q.data());
    EXPECT_EQ(p.rejected, p.confidence < 0.8);
    (p.rejected ? rejected : accepted)++;
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(accepted, 0);

  // Threshold 1 rejects everything (no probability reaches 1 after libsvm's clamping of the
  // pairwise estimates), threshold 0 nothing.
  const auto q = test::randomQueries(data, 1, 16)[0];
  svm.setRejectionThreshold(1.0);
  EXPECT_TRUE(svm.predict(q.data()).rejected);
  svm.setRejectionThreshold(0.0);
  EXPECT_FALSE(svm.predict(q.data()).rejected);
  EXPECT_THROW(svm.setRejectionThreshold(1.5), std::invalid_argument);
  EXPECT_THROW(svm.setRejectionThreshold(std::nan("")), std::invalid_argument);
}

TEST(SvmClassifier, NonFiniteFeaturesAreRejectedNotGuessed) {
  const PostureDataset data = test::syntheticDataset(3, 10, 0.1, 25);
  SvmPostureClassifier svm;
  svm.train(data);
  std::vector<double> x(data.row(0), data.row(0) + 9);
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    x[2] = bad;
    const Prediction p = svm.predict(x.data());
    EXPECT_TRUE(p.rejected);
    EXPECT_EQ(p.label, -1);
    EXPECT_EQ(p.confidence, 0.0);
    EXPECT_EQ(p.class_count, 3);
    EXPECT_EQ(svm.predictLabel(x.data()), -1);
  }
}

TEST(SvmClassifier, TrainingIsReproducible) {
  const PostureDataset data = test::syntheticDataset(4, 20, 0.5, 17);
  SvmPostureClassifier a, b;
  a.train(data);
  b.train(data);
  for (const auto& q : test::randomQueries(data, 50, 18)) {
    const Prediction pa = a.predict(q.data()), pb = b.predict(q.data());
    EXPECT_EQ(pa.label, pb.label);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(pa.probability[c], pb.probability[c]);
  }
}

TEST(SvmClassifier, LibsvmModelIsTheThesisConfiguration) {
  const PostureDataset data = test::syntheticDataset(3, 10, 0.2, 19);
  SvmPostureClassifier svm;
  svm.train(data);
  const svm_model& m = svm.libsvmModel();
  EXPECT_EQ(m.param.svm_type, C_SVC);
  EXPECT_EQ(m.param.kernel_type, LINEAR);
  EXPECT_EQ(svm_check_probability_model(&m), 1);
  EXPECT_EQ(m.nr_class, 3);
  EXPECT_DOUBLE_EQ(svm.options().C, 1.0);
  // Training features are scaled to exactly [-1, 1].
  std::vector<double> lo(9, 1e9), hi(9, -1e9), s(9);
  for (std::size_t i = 0; i < data.size(); ++i) {
    svm.scaling().apply(data.row(i), s.data());
    for (int k = 0; k < 9; ++k) {
      lo[k] = std::min(lo[k], s[k]);
      hi[k] = std::max(hi[k], s[k]);
    }
  }
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(lo[k], -1.0, 1e-12);
    EXPECT_NEAR(hi[k], 1.0, 1e-12);
  }
}

TEST(SvmClassifier, ConstantFeatureScalesToZero) {
  PostureDataset data = test::syntheticDataset(2, 10, 0.1, 20);
  for (std::size_t i = 0; i < data.size(); ++i) data.features[i * 9 + 4] = 0.05;
  SvmPostureClassifier svm;
  svm.train(data);
  EXPECT_EQ(svm.scaling().scale(4, 0.05), 0.0);
  EXPECT_EQ(svm.scaling().scale(4, 0.50), 0.0);
  for (std::size_t i = 0; i < data.size(); ++i)
    EXPECT_EQ(svm.predict(data.row(i)).label, data.labels[i]);
}

TEST(SvmClassifier, UnusableTrainingDataIsRefused) {
  SvmPostureClassifier svm;
  PostureDataset empty = test::syntheticDataset(3, 0, 0.1, 21);
  EXPECT_THROW(svm.train(empty), std::invalid_argument);

  PostureDataset one_class = test::syntheticDataset(1, 5, 0.1, 22);
  EXPECT_THROW(svm.train(one_class), std::invalid_argument);

  PostureDataset missing = test::syntheticDataset(3, 5, 0.1, 23);
  missing.class_names.push_back("never_seen");
  try {
    svm.train(missing);
    FAIL() << "a class without samples was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("never_seen"), std::string::npos) << e.what();
  }

  PostureDataset nan = test::syntheticDataset(3, 5, 0.1, 24);
  nan.features[7] = std::nan("");
  EXPECT_THROW(svm.train(nan), std::invalid_argument);
  EXPECT_FALSE(svm.trained());
  EXPECT_THROW(svm.save(::testing::TempDir() + "untrained.model"), std::logic_error);
}
