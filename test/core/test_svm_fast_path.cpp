// The fast linear one-vs-one path must give libsvm's own answers: the same labels as
// svm_predict and svm_predict_probability, and the same probabilities to 1e-9.
#include <gtest/gtest.h>
#include <svm.h>

#include <cmath>

#include "sign_hand/classify/svm_classifier.h"
#include "test_svm_synthetic.h"

using namespace sign_hand::core;

namespace {

struct Case {
  int classes;
  double spread;
};

class FastPathMatchesLibsvm : public ::testing::TestWithParam<Case> {};

TEST_P(FastPathMatchesLibsvm, LabelsIdenticalProbabilitiesWithin1e9) {
  const Case c = GetParam();
  const PostureDataset data = test::syntheticDataset(c.classes, 30, c.spread, 100 + c.classes);
  SvmPostureClassifier svm;
  svm.train(data);
  ASSERT_EQ(svm.classCount(), c.classes);
  ASSERT_EQ(svm.fast().pairCount(), c.classes * (c.classes - 1) / 2);

  const auto queries = test::randomQueries(data, 2000, 7 + c.classes);
  int uncertain = 0;  // queries whose top probability is < 0.9: the ambiguous region is exercised
  double max_diff = 0.0;
  for (const auto& q : queries) {
    const Prediction fast = svm.predict(q.data());
    const Prediction ref = svm.predictWithLibsvm(q.data());
    ASSERT_EQ(fast.label, ref.label);
    ASSERT_EQ(fast.class_count, c.classes);
    double sum = 0.0;
    for (int k = 0; k < c.classes; ++k) {
      max_diff = std::max(max_diff, std::fabs(fast.probability[k] - ref.probability[k]));
      sum += fast.probability[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    EXPECT_EQ(svm.predictLabel(q.data()), svm.predictLabelWithLibsvm(q.data()));
    if (ref.confidence < 0.9) ++uncertain;
  }
  EXPECT_LT(max_diff, 1e-9);
  EXPECT_GT(uncertain, 0) << "the queries never reach the model's uncertain region";
}

INSTANTIATE_TEST_SUITE_P(ClassCounts, FastPathMatchesLibsvm,
                         ::testing::Values(Case{2, 0.6}, Case{3, 0.5}, Case{10, 0.4},
                                           Case{19, 0.35}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::to_string(info.param.classes) + "_classes";
                         });

TEST(FastPath, DecisionValuesMatchLibsvm) {
  const PostureDataset data = test::syntheticDataset(4, 20, 0.5, 3);
  SvmPostureClassifier svm;
  svm.train(data);
  const auto queries = test::randomQueries(data, 200, 5);
  std::vector<double> fast(svm.fast().pairCount());
  for (const auto& q : queries) {
    svm.fast().decisionValues(q.data(), fast.data());
    // libsvm on the scaled vector
    std::vector<double> scaled(data.dimension);
    svm.scaling().apply(q.data(), scaled.data());
    std::vector<svm_node> nodes(data.dimension + 1);
    toLibsvmNodes(scaled.data(), data.dimension, nodes.data());
    std::vector<double> ref(fast.size());
    svm_predict_values(&svm.libsvmModel(), nodes.data(), ref.data());
    for (std::size_t p = 0; p < ref.size(); ++p)
      EXPECT_NEAR(fast[p], ref[p], 1e-12 * (1 + std::fabs(ref[p])));
  }
}

}  // namespace
