// The discrete HMM: forward likelihood, Baum-Welch, left-right structure, the k-means
// quantiser, and the gesture classifier built from them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/dynamic/dhmm_classifier.h"
#include "sign_hand/dynamic/discrete_hmm.h"
#include "sign_hand/dynamic/kmeans_quantiser.h"
#include "sign_hand/sim/synthetic_gestures.h"
#include "test_model_text.h"
#include "test_util.h"

namespace core = sign_hand::core;

using sign_hand::test::tempPath;

namespace {

core::DiscreteHmm twoStateModel() {
  core::DiscreteHmm h(2, 2);
  h.setPi(0, 0.6), h.setPi(1, 0.4);
  h.setA(0, 0, 0.7), h.setA(0, 1, 0.3), h.setA(1, 0, 0.4), h.setA(1, 1, 0.6);
  h.setB(0, 0, 0.9), h.setB(0, 1, 0.1), h.setB(1, 0, 0.2), h.setB(1, 1, 0.8);
  return h;
}

}  // namespace

TEST(DiscreteHmm, ForwardLikelihoodOfAHandWorkedModel) {
  // pi = (0.6, 0.4), A = [0.7 0.3; 0.4 0.6], B = [0.9 0.1; 0.2 0.8], O = (0, 1, 1).
  //   alpha_1 = (0.6 * 0.9, 0.4 * 0.2)                              = (0.54, 0.08)
  //   alpha_2 = ((0.54*0.7 + 0.08*0.4) * 0.1, (0.54*0.3 + 0.08*0.6) * 0.8)
  //           = (0.410 * 0.1, 0.210 * 0.8)                          = (0.041, 0.168)
  //   alpha_3 = ((0.041*0.7 + 0.168*0.4) * 0.1, (0.041*0.3 + 0.168*0.6) * 0.8)
  //           = (0.0959 * 0.1, 0.1131 * 0.8)                        = (0.00959, 0.09048)
  //   P(O) = 0.00959 + 0.09048 = 0.10007
  const core::DiscreteHmm h = twoStateModel();
  EXPECT_NEAR(h.logLikelihood({0}), std::log(0.62), 1e-12);
  EXPECT_NEAR(h.logLikelihood({0, 1}), std::log(0.209), 1e-12);
  EXPECT_NEAR(h.logLikelihood({0, 1, 1}), std::log(0.10007), 1e-12);
  EXPECT_THROW(h.logLikelihood({0, 2}), std::invalid_argument);
  EXPECT_THROW(h.logLikelihood(std::vector<int>{}), std::invalid_argument);
}

TEST(DiscreteHmm, ScalingKeepsLongSequencesFinite) {
  const core::DiscreteHmm h = twoStateModel();
  std::vector<int> obs(5000);
  for (std::size_t t = 0; t < obs.size(); ++t) obs[t] = (t / 7) % 2;
  const double ll = h.logLikelihood(obs);
  EXPECT_TRUE(std::isfinite(ll));
  EXPECT_LT(ll, -1000.0);  // P(O) itself is far below the smallest double
}

TEST(DiscreteHmm, ImpossibleSequenceHasMinusInfinity) {
  core::DiscreteHmm h(2, 2);
  h.setPi(0, 1.0);
  h.setA(0, 0, 1.0), h.setA(1, 1, 1.0);
  h.setB(0, 0, 1.0), h.setB(1, 1, 1.0);  // state 0 only ever emits 0, and never leaves
  EXPECT_EQ(h.logLikelihood({0, 0, 0}), 0.0);
  EXPECT_EQ(h.logLikelihood({0, 1}), -std::numeric_limits<double>::infinity());
}

TEST(DiscreteHmm, BaumWelchIncreasesTheLikelihoodMonotonically) {
  std::mt19937 rng(3);
  // Sequences from a known left-right generator: 0s, then 1s, then 2s, of random lengths.
  std::vector<std::vector<int>> seqs;
  std::uniform_int_distribution<int> len(3, 8), noise(0, 9);
  for (int s = 0; s < 12; ++s) {
    std::vector<int> o;
    for (int phase = 0; phase < 3; ++phase)
      for (int t = len(rng); t > 0; --t) o.push_back(noise(rng) == 0 ? (phase + 1) % 3 : phase);
    seqs.push_back(o);
  }
  for (int delta : {1, 2, 0}) {
    core::DiscreteHmm h = core::DiscreteHmm::random(4, 3, delta, rng);
    const std::vector<double> history = h.train(seqs, 60, 0.0, 0.0);  // pure EM
    ASSERT_GE(history.size(), 10u);
    for (std::size_t i = 1; i < history.size(); ++i)
      EXPECT_GE(history[i], history[i - 1] - 1e-9 * std::fabs(history[i - 1]))
          << "delta " << delta << " step " << i;
    EXPECT_GT(history.back(), history.front() + 1.0);
    // The trained model gives each training sequence the likelihood the history reports.
    double total = 0.0;
    for (const auto& s : seqs) total += h.logLikelihood(s);
    EXPECT_NEAR(total, history.back(), 1e-9 * std::fabs(total));
  }
}

TEST(DiscreteHmm, LeftRightZerosStayZero) {
  std::mt19937 rng(8);
  core::DiscreteHmm h = core::DiscreteHmm::random(6, 5, 1, rng);
  std::vector<std::vector<int>> seqs;
  std::uniform_int_distribution<int> sym(0, 4);
  for (int s = 0; s < 8; ++s) {
    std::vector<int> o(20);
    for (int& v : o) v = sym(rng);
    seqs.push_back(o);
  }
  h.train(seqs, 30, 1e-9, 1e-3);
  EXPECT_EQ(h.pi(0), 1.0);
  for (int i = 0; i < 6; ++i) {
    double row = 0.0, emit = 0.0;
    for (int j = 0; j < 6; ++j) {
      if (j < i || j > i + 1) {
        EXPECT_EQ(h.a(i, j), 0.0) << i << " -> " << j;
      }
      row += h.a(i, j);
    }
    for (int k = 0; k < 5; ++k) {
      EXPECT_GE(h.b(i, k), 1e-3 * (1 - 1e-9));  // the floor holds
      emit += h.b(i, k);
    }
    if (i > 0) {
      EXPECT_EQ(h.pi(i), 0.0);
    }
    EXPECT_NEAR(row, 1.0, 1e-12);
    EXPECT_NEAR(emit, 1.0, 1e-12);
  }
}

TEST(KMeansQuantiser, FindsWellSeparatedClusters) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0.0, 0.1);
  const double centres[4][3] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}};
  std::vector<double> points;
  std::vector<int> truth;
  for (int i = 0; i < 400; ++i) {
    const int c = i % 4;
    for (int d = 0; d < 3; ++d) points.push_back(centres[c][d] + g(rng));
    truth.push_back(c);
  }
  const core::KMeansQuantiser q = core::KMeansQuantiser::train(points.data(), 400, 3, 4, 11);
  ASSERT_EQ(q.clusters(), 4);
  // Every true cluster maps to one symbol, and different clusters to different symbols.
  int symbol_of[4] = {-1, -1, -1, -1};
  for (int i = 0; i < 400; ++i) {
    const int s = q.quantise(points.data() + 3 * i);
    if (symbol_of[truth[i]] < 0) symbol_of[truth[i]] = s;
    ASSERT_EQ(s, symbol_of[truth[i]]);
  }
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) EXPECT_NE(symbol_of[a], symbol_of[b]);
  for (int c = 0; c < 4; ++c)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(q.centroid(symbol_of[c])[d], centres[c][d], 0.05);
  // Seeded: the same data and seed give the same centroids.
  EXPECT_EQ(core::KMeansQuantiser::train(points.data(), 400, 3, 4, 11).centroids(), q.centroids());
  EXPECT_THROW(core::KMeansQuantiser::train(points.data(), 3, 3, 4, 1), std::invalid_argument);
}

TEST(DhmmClassifier, RecognisesSyntheticGestures) {
  sign_hand::sim::SyntheticGestureOptions so;
  so.classes = 5;
  so.samples_per_class = 20;
  so.seed = 4;
  const core::GestureDataset all = sign_hand::sim::makeSyntheticGestures(so);
  core::GestureDataset train;
  train.feature_name = "synthetic";
  train.dimension = 21;
  train.class_names = all.class_names;
  std::vector<std::pair<core::TimeSeries, int>> tests;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i % 20 < 10)
      train.add(all.samples[i], all.labels[i]);
    else
      tests.emplace_back(all.samples[i], all.labels[i]);
  }
  core::DhmmClassifier hmm;
  hmm.train(train);
  EXPECT_EQ(hmm.quantiser().clusters(), 20);
  int correct = 0;
  core::DhmmWorkspace ws;
  for (const auto& [s, label] : tests) {
    const core::DhmmPrediction p = hmm.predict(s, &ws);
    double sum = 0.0;
    for (int c = 0; c < p.class_count; ++c) sum += p.class_posterior[c];
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_EQ(p.confidence, p.class_posterior[p.label]);
    EXPECT_EQ(p.rejected, !(p.confidence > 0.2));
    correct += p.label == label;
  }
  EXPECT_GE(correct, static_cast<int>(tests.size()) * 8 / 10);

  // Round trip through the model file: identical likelihoods.
  const std::string path = tempPath("hmm.model");
  hmm.save(path);
  const core::DhmmClassifier back =
      core::DhmmClassifier::load(path, {"synthetic", 21, train.class_names, 5});
  for (const auto& [s, label] : tests) {
    const core::DhmmPrediction a = hmm.predict(s), b = back.predict(s);
    ASSERT_EQ(a.label, b.label);
    for (int c = 0; c < a.class_count; ++c)
      ASSERT_EQ(a.class_log_likelihood[c], b.class_log_likelihood[c]);
  }
  EXPECT_THROW(core::DhmmClassifier::load(path, {"gesture_directions_21d", 0, {}, 0}),
               core::ModelFileError);

  // A transition that breaks the left-right structure is refused, with file and line.
  std::string t = sign_hand::test::readAll(path);
  const std::size_t at = t.find("\na_0 ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = t.find('\n', at + 1);
  std::string row = "\na_0 0.5 0 0.5";
  for (int j = 3; j < 10; ++j) row += " 0";
  t.replace(at, end - at, row);
  std::ofstream(path) << sign_hand::test::resealedModel(t);
  try {
    core::DhmmClassifier::load(path);
    ADD_FAILURE() << "loaded a broken model";
  } catch (const core::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("breaks the left-right structure"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(DhmmClassifier, RefusesUnusableInput) {
  core::DhmmClassifier hmm;
  EXPECT_THROW(hmm.predict(core::TimeSeries(30, 21)), std::logic_error);
  core::DhmmOptions o;
  o.delta = 0;
  EXPECT_THROW(core::DhmmClassifier{o}, std::invalid_argument);
  o = {};
  o.rejection_threshold = 1.5;
  EXPECT_THROW(core::DhmmClassifier{o}, std::invalid_argument);
  sign_hand::sim::SyntheticGestureOptions so;
  so.classes = 2;
  so.samples_per_class = 1;
  so.min_length = so.max_length = 5;
  o = {};
  core::DhmmClassifier small(o);
  EXPECT_THROW(small.train(sign_hand::sim::makeSyntheticGestures(so)),
               std::invalid_argument);  // 10 frames, 20 symbols
}
