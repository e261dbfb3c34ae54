// ANBC (anbc_classifier.h) against a hand-worked example: class means and sample sigmas,
// the weighted log-likelihood of a point, the null-rejection threshold from the training
// log-likelihoods, per-dimension weights, the adaptive ring buffer; save/load and corrupt
// model files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/anbc_classifier.h"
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

// Class A: (0,0) (2,0) (1,3) (1,1); class B: the same shifted by (10, 10).
//   A dim 0: 0 2 1 1 -> mean 1, sample variance (1 + 1 + 0 + 0) / 3 = 2/3, sigma 0.816497
//   A dim 1: 0 0 3 1 -> mean 1, sample variance (1 + 1 + 4 + 0) / 3 = 2,   sigma 1.414214
PostureDataset example() {
  PostureDataset d;
  d.feature_name = "test_feature";
  d.feature_units = "m";
  d.dimension = 2;
  d.class_names = {"A", "B"};
  const double a[4][2] = {{0, 0}, {2, 0}, {1, 3}, {1, 1}};
  for (const auto& r : a) d.add(r, 0, "s1");
  for (const auto& r : a) {
    const double b[2] = {r[0] + 10, r[1] + 10};
    d.add(b, 1, "s1");
  }
  return d;
}

// log N(x; mu, sigma) = -log(sigma) - log(sqrt(2 pi)) - (x - mu)^2 / (2 sigma^2)
constexpr double kLogSqrt2Pi = 0.918938533204672742;
// For class A: constant part C = -2 log sqrt(2 pi) - log(0.816497) - log(1.414214)
//                             = -1.837877 + 0.202733 - 0.346574 = -1.981718
const double kC = -2 * kLogSqrt2Pi - 0.5 * std::log(2.0 / 3.0) - 0.5 * std::log(2.0);

AnbcOptions exampleOptions() {
  AnbcOptions o;
  o.gamma = 2.0;
  o.rejection_threshold = 0.0;  // only the null rejection, to test it alone
  return o;
}

}  // namespace

TEST(AnbcClassifier, GaussiansAreTheClassMeansAndSampleSigmas) {
  AnbcClassifier anbc(exampleOptions());
  anbc.train(example());
  EXPECT_NEAR(anbc.mean(0)[0], 1.0, 1e-15);
  EXPECT_NEAR(anbc.mean(0)[1], 1.0, 1e-15);
  EXPECT_NEAR(anbc.sigma(0)[0], std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(anbc.sigma(0)[1], std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(anbc.mean(1)[0], 11.0, 1e-14);
  EXPECT_NEAR(anbc.sigma(1)[1], std::sqrt(2.0), 1e-14);
}

TEST(AnbcClassifier, LogLikelihoodOfAPoint) {
  AnbcClassifier anbc(exampleOptions());
  anbc.train(example());
  // x = (1, 2): z0^2 = 0, z1^2 = 1/2 -> L_A = C - 1/4 = -2.231718.
  // L_B: z0^2 = 100 / (2/3) = 150, z1^2 = 81 / 2 = 40.5 -> L_B = C - 95.25 = -97.231718.
  const double x[2] = {1, 2};
  double ll[2];
  anbc.logLikelihoods(x, ll);
  EXPECT_NEAR(ll[0], -2.231718, 1e-6);
  EXPECT_NEAR(ll[1], -97.231718, 1e-6);
  const Prediction p = anbc.predict(x);
  EXPECT_EQ(p.label, 0);
  // P(B|x) = exp(L_B - L_A) / (1 + exp(L_B - L_A)) = exp(-95) / (1 + exp(-95)).
  EXPECT_NEAR(p.probability[1], std::exp(-95.0), 1e-50);
  EXPECT_NEAR(p.confidence, 1.0, 1e-15);
  EXPECT_FALSE(p.rejected);
}

TEST(AnbcClassifier, NullRejectionThresholdFromTrainingLogLikelihoods) {
  AnbcClassifier anbc(exampleOptions());
  anbc.train(example());
  // Training rows of A: (0,0), (2,0), (1,3): z0^2 + z1^2 = 1.5 + 0.5 = 2 -> L = C - 1;
  // (1,1): L = C. Mean C - 3/4, deviations -1/4 x3 and +3/4: sample std
  // sqrt((3/16 + 9/16) / 3) = 0.5. Threshold (gamma 2): C - 3/4 - 1 = -3.731718.
  EXPECT_NEAR(anbc.nullThreshold(0), kC - 1.75, 1e-12);
  EXPECT_NEAR(anbc.nullThreshold(0), -3.731718, 1e-6);
  EXPECT_NEAR(anbc.nullThreshold(1), kC - 1.75, 1e-12);
  // Query (1, 1 + a): L = C - a^2 / 4, rejected when a^2 > 7 (a > 2.6458).
  const double inside[2] = {1, 3.6};   // a^2 = 6.76: L = -3.671718
  const double outside[2] = {1, 3.7};  // a^2 = 7.29: L = -3.804218
  EXPECT_FALSE(anbc.predict(inside).rejected);
  const Prediction p = anbc.predict(outside);
  EXPECT_TRUE(p.rejected);
  EXPECT_EQ(p.label, 0);  // still says what it nearly recognised
  // gamma 4: threshold C - 0.75 - 2 = -4.731718; (1, 3.7) is accepted.
  anbc.setGamma(4.0);
  EXPECT_NEAR(anbc.nullThreshold(0), kC - 2.75, 1e-12);
  EXPECT_FALSE(anbc.predict(outside).rejected);
}

TEST(AnbcClassifier, WeightsScaleEachDimensionsLogDensity) {
  AnbcClassifier anbc(exampleOptions());
  anbc.train(example());
  const double x[2] = {1, 1};
  double ll[2];
  // Weights (1, 0): only dimension 0: -log(0.816497) - 0.918939 = -0.716206.
  anbc.setWeights(0, {1.0, 0.0});
  anbc.logLikelihoods(x, ll);
  EXPECT_NEAR(ll[0], -0.716206, 1e-6);
  // Weights (2, 1): 2 * (-0.716206) + (-log(1.414214) - 0.918939 = -1.265512) = -2.697925.
  anbc.setWeights(0, {2.0, 1.0});
  anbc.logLikelihoods(x, ll);
  EXPECT_NEAR(ll[0], -2.697925, 1e-6);
  // The threshold follows the weights: rows (0,0) (2,0): 2 * (-0.716206 - 0.75) + (-1.265512
  // - 0.25) = -4.447924; (1,3): 2 * -0.716206 + (-1.265512 - 1) = -3.697924; (1,1): -2.697924.
  // mean -3.822924, sample std sqrt((0.390625 * 2 + 0.015625 + 1.265625) / 3) = 0.829156.
  EXPECT_NEAR(anbc.nullThreshold(0), -3.822924 - 2 * 0.829156, 1e-5);
  EXPECT_THROW(anbc.setWeights(0, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(anbc.setWeights(0, {1.0}), std::invalid_argument);
  EXPECT_THROW(anbc.setWeights(0, {-1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(anbc.setWeights(2, {1.0, 1.0}), std::invalid_argument);
}

TEST(AnbcClassifier, AdaptiveBufferKeepsTheLatestRowsAndRefits) {
  AnbcOptions o = exampleOptions();
  o.buffer_size = 2;
  AnbcClassifier anbc(o);
  anbc.train(example());
  const double two[2] = {2, 1}, four[2] = {4, 1};
  anbc.bufferSample(two, 0);
  anbc.bufferSample(two, 0);
  EXPECT_NEAR(anbc.mean(0)[0], 1.0, 1e-15);  // nothing changes before adapt()
  EXPECT_EQ(anbc.adapt(), 2u);
  // A dim 0: training 0 2 1 1 + buffer 2 2 -> mean 8/6.
  EXPECT_NEAR(anbc.mean(0)[0], 8.0 / 6.0, 1e-12);
  // A third row pushes out the oldest: buffer (4,1), (2,1) -> 0 2 1 1 4 2, mean 10/6.
  anbc.bufferSample(four, 0);
  EXPECT_EQ(anbc.bufferedSamples(), 2u);
  anbc.adapt();
  EXPECT_NEAR(anbc.mean(0)[0], 10.0 / 6.0, 1e-12);
  EXPECT_NEAR(anbc.mean(1)[0], 11.0, 1e-12);  // B untouched
  // Retraining forgets the buffer.
  anbc.train(example());
  EXPECT_EQ(anbc.bufferedSamples(), 0u);
  EXPECT_NEAR(anbc.mean(0)[0], 1.0, 1e-15);
}

TEST(AnbcClassifier, PredictAndAdaptBuffersAcceptedPredictionsOnly) {
  AnbcOptions o = exampleOptions();
  o.buffer_size = 4;
  o.adapt_every = 1;
  AnbcClassifier anbc(o);
  anbc.train(example());
  // (1,1) is accepted as A and refits at once: dim 0 rows 0 2 1 1 1 -> mean 1,
  // sample variance 2/4 -> sigma sqrt(0.5).
  const double x[2] = {1, 1};
  EXPECT_FALSE(anbc.predictAndAdapt(x).rejected);
  EXPECT_EQ(anbc.bufferedSamples(), 1u);
  EXPECT_NEAR(anbc.sigma(0)[0], std::sqrt(0.5), 1e-12);
  // (5, 5) is far from both classes: rejected, not buffered.
  const double far[2] = {5, 5};
  EXPECT_TRUE(anbc.predictAndAdapt(far).rejected);
  EXPECT_EQ(anbc.bufferedSamples(), 1u);
}

TEST(AnbcClassifier, ConfidenceThresholdRejectsAmbiguousPoints) {
  AnbcOptions o;
  o.null_rejection = false;
  AnbcClassifier anbc(o);
  anbc.train(example());
  // Halfway between the class means the posteriors are equal: 0.5 < 0.8.
  const double mid[2] = {6, 6};
  const Prediction p = anbc.predict(mid);
  EXPECT_NEAR(p.confidence, 0.5, 1e-12);
  EXPECT_TRUE(p.rejected);
  EXPECT_EQ(p.label, 0);  // an exact tie goes to the lower index
}

TEST(AnbcClassifier, NonFiniteAndUnusableInput) {
  AnbcClassifier anbc;
  anbc.train(example());
  const double bad[2] = {1, std::nan("")};
  EXPECT_EQ(anbc.predict(bad).label, -1);
  EXPECT_EQ(anbc.predictLabel(bad), -1);
  PostureDataset one = example();
  one.labels.resize(5);  // class B left with a single row
  one.features.resize(10);
  one.subjects.resize(5);
  EXPECT_THROW(AnbcClassifier().train(one), std::invalid_argument);
  AnbcOptions o;
  o.gamma = -1;
  EXPECT_THROW(AnbcClassifier{o}, std::invalid_argument);
}

// Issue 10: train() called directly skips a sparse class by name, as train/evaluate do
// (skipSparseClasses), instead of stopping; with fewer than two classes left it refuses,
// naming the class.
TEST(AnbcClassifier, TrainSkipsASparseClassByName) {
  PostureDataset three = example();
  three.class_names.push_back("C");
  const double lone[2] = {-20, 5};
  three.add(lone, 2, "s1");
  AnbcClassifier anbc(exampleOptions());
  anbc.train(three);
  ASSERT_EQ(anbc.classNames(), (std::vector<std::string>{"A", "B"}));
  ASSERT_EQ(anbc.skippedClasses().size(), 1u);
  EXPECT_EQ(anbc.skippedClasses()[0], "class C skipped: 1 row, anbc needs at least 2");
  // The same model as one trained without the class.
  AnbcClassifier two(exampleOptions());
  two.train(example());
  EXPECT_TRUE(two.skippedClasses().empty());
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(anbc.mean(c), two.mean(c));
    EXPECT_EQ(anbc.sigma(c), two.sigma(c));
    EXPECT_DOUBLE_EQ(anbc.nullThreshold(c), two.nullThreshold(c));
  }
  EXPECT_EQ(anbc.trainingSamples(), 8u);
  // A second train() forgets what the first skipped.
  anbc.train(example());
  EXPECT_TRUE(anbc.skippedClasses().empty());

  PostureDataset sparse = example();
  sparse.labels.resize(5);  // class B left with a single row: one class remains
  sparse.features.resize(10);
  sparse.subjects.resize(5);
  try {
    AnbcClassifier().train(sparse);
    ADD_FAILURE() << "trained with one class";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("class B skipped: 1 row, anbc needs at least 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(AnbcClassifier, SaveLoadPredictsIdentically) {
  for (bool scaling : {false, true}) {
    AnbcOptions o;
    o.scaling = scaling;
    o.gamma = 3.0;
    o.buffer_size = 10;
    AnbcClassifier anbc(o);
    const PostureDataset train = test::syntheticDataset(4, 20, 0.5, 3);
    anbc.train(train);
    anbc.setWeights(1, std::vector<double>(9, 0.5));
    const std::string path = tempPath(scaling ? "scaled.model" : "plain.model");
    anbc.save(path);
    const std::unique_ptr<PostureClassifier> loaded = loadPostureClassifier(path);
    ASSERT_EQ(loaded->type(), "anbc");
    auto* a = dynamic_cast<AnbcClassifier*>(loaded.get());
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->weights(1), std::vector<double>(9, 0.5));
    EXPECT_EQ(a->nullThreshold(2), anbc.nullThreshold(2));
    EXPECT_EQ(a->trainingSamples(), train.size());
    const PostureDataset queries = test::syntheticDataset(4, 25, 0.8, 4);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const Prediction p = anbc.predict(queries.row(i)), q = loaded->predict(queries.row(i));
      EXPECT_EQ(p.label, q.label);
      EXPECT_EQ(p.confidence, q.confidence);
      EXPECT_EQ(p.rejected, q.rejected);
    }
    // The loaded model adapts from the saved training rows as the original does.
    anbc.bufferSample(queries.row(0), 2);
    a->bufferSample(queries.row(0), 2);
    anbc.adapt();
    a->adapt();
    EXPECT_EQ(a->mean(2), anbc.mean(2));
  }
}

TEST(AnbcClassifier, CorruptModelFilesNameFileAndLine) {
  AnbcClassifier anbc(exampleOptions());
  anbc.train(example());
  const std::string good = tempPath("good.model");
  anbc.save(good);
  const std::string text = readAll(good);
  const std::string path = tempPath("bad.model");
  auto error = [&](const std::string& from, const std::string& to) -> std::string {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    writeAll(path, sign_hand::test::resealedModel(t.replace(at, from.size(), to)));
    try {
      AnbcClassifier::load(path);
    } catch (const ModelFileError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("gamma 2", "gamma 2"), "");
  // The first "sigma" line is class A's.
  const int sigma_line = lineOf(text, "sigma ");
  EXPECT_EQ(error("\nsigma ", "\nsigma -1 "),
            path + ":" + std::to_string(sigma_line) + ": [class_0] 'sigma' needs 2 values, has 3");
  const std::size_t sigma_at = text.find("\nsigma ") + 1;
  const std::string sigma_entry = text.substr(sigma_at, text.find('\n', sigma_at) - sigma_at);
  EXPECT_EQ(error(sigma_entry, "sigma 0 1"),
            path + ":" + std::to_string(sigma_line) + ": [class_0] sigma values must be positive");
  const int weights_line = lineOf(text, "weights ");
  EXPECT_EQ(error("weights 1 1", "weights 0 0"),
            path + ":" + std::to_string(weights_line) +
                ": [class_0] weights: at least one weight must be positive");
  EXPECT_EQ(error("[class_1]", "[class_9]"), path + ": missing section [class_1]");
  const int gamma_line = lineOf(text, "gamma ");
  EXPECT_EQ(error("gamma 2", "gamma x"), path + ":" + std::to_string(gamma_line) +
                                             ": [anbc] 'gamma' value 1 'x' is not a finite number");
  // Class B keeps one training row: the adaptive refit needs two.
  const int rows_line = lineOf(text, "[rows]");
  std::string one_b = text;
  for (const char* row : {"\n1 12 10\n", "\n1 11 13\n", "\n1 11 11\n"})
    one_b.replace(one_b.find(row) + 1, 1, "0");
  writeAll(path, sign_hand::test::resealedModel(one_b));
  EXPECT_THROW(
      {
        try {
          AnbcClassifier::load(path);
        } catch (const ModelFileError& e) {
          EXPECT_EQ(std::string(e.what()), path + ":" + std::to_string(rows_line) +
                                               ": [rows] fewer than 2 training rows for class B");
          throw;
        }
      },
      ModelFileError);
}
