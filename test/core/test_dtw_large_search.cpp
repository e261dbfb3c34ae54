// The pruned all-templates search at the size issue 10 asks for (2000 templates x 66-D, a
// skeleton gesture set with every sample a template): bit-identical to the exhaustive search
// in label, distance, tie-break and the rejection that depends on the distance. The data is
// generated here (seeded), never stored.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/sim/synthetic_gestures.h"

namespace core = sign_hand::core;

TEST(DtwLargeSearch, PrunedIsBitIdenticalToExhaustiveAt2000TemplatesOf66Dims) {
  sign_hand::sim::SyntheticGestureOptions o;
  o.classes = 20;
  o.samples_per_class = 100;
  o.dims = 66;
  o.min_length = 28;
  o.max_length = 32;
  o.seed = 2026;
  core::GestureDataset train = sign_hand::sim::makeSyntheticGestures(o);
  // Per-sample offsets (people differ), and a sample copied into another class: a query equal
  // to it ties between two templates of different classes, which the lowest index wins.
  std::mt19937 rng(7);
  std::normal_distribution<double> shift(0.0, 0.1), noise(0.0, 0.05);
  for (core::TimeSeries& s : train.samples) {
    std::vector<double> offset(s.dims);
    for (double& v : offset) v = shift(rng);
    for (int t = 0; t < s.length(); ++t)
      for (int k = 0; k < s.dims; ++k) s.frame(t)[k] += offset[k];
  }
  const core::TimeSeries duplicate = train.samples[1234];
  train.samples[17] = duplicate;
  ASSERT_NE(train.labels[17], train.labels[1234]);
  ASSERT_EQ(train.size(), 2000u);

  core::DtwOptions opt;
  opt.smoothing_factor = 1;
  opt.templates = core::DtwTemplateSelection::kAllSamples;
  opt.rejection_gamma = 0.0;  // threshold = mean nearest distance: about half are rejected
  core::DtwClassifier dtw(opt);
  dtw.train(train);
  ASSERT_EQ(dtw.templateCount(), 2000);

  // Queries: fresh samples of the classes (same prototypes, more samples, other offsets),
  // templates plus noise (close calls), exact templates (distance 0; one of them the tie),
  // and noise that belongs to no class; grouped by length (the workspace keeps lengths).
  o.samples_per_class = 103;
  const core::GestureDataset more = sign_hand::sim::makeSyntheticGestures(o);
  std::vector<core::TimeSeries> queries;
  std::vector<int> seen(o.classes, 0);
  for (std::size_t i = 0; i < more.size(); ++i)
    if (seen[more.labels[i]]++ >= 100) queries.push_back(more.samples[i]);
  for (int t = 0; t < 2000; t += 97) {
    core::TimeSeries s = dtw.templateSeries(t);
    for (double& v : s.data) v += noise(rng);
    queries.push_back(s);
  }
  queries.push_back(duplicate);
  queries.push_back(dtw.templateSeries(555));
  for (int q = 0; q < 5; ++q) {
    core::TimeSeries s(30, 66);
    for (double& v : s.data) v = 2.0 * noise(rng) * 20.0;
    queries.push_back(s);
  }
  std::stable_sort(queries.begin(), queries.end(),
                   [](const auto& a, const auto& b) { return a.length() < b.length(); });

  core::DtwWorkspace ws;
  int rejected = 0, accepted = 0, pruned = 0, computed = 0;
  for (const core::TimeSeries& q : queries) {
    const core::DtwPrediction a = dtw.predict(q, &ws, core::DtwSearch::kExhaustive);
    const core::DtwPrediction b = dtw.predict(q, &ws, core::DtwSearch::kPruned);
    ASSERT_EQ(a.label, b.label);
    ASSERT_EQ(a.distance, b.distance);  // bit-identical
    ASSERT_EQ(a.threshold, b.threshold);
    ASSERT_EQ(a.rejected, b.rejected);
    ASSERT_EQ(a.confidence, b.confidence);
    for (int c = 0; c < a.class_count; ++c)
      if (b.class_distance_exact[c])
        ASSERT_EQ(b.class_distance[c], a.class_distance[c]);
      else
        ASSERT_LE(b.class_distance[c], a.class_distance[c] * (1 + 1e-9));
    (a.rejected ? rejected : accepted) += 1;
    pruned += b.templates_pruned + b.templates_abandoned;
    computed += b.templates_computed;
  }
  // The tie: distance 0 to templates 17 and 1234; the lower index's class wins.
  const core::DtwPrediction tie = dtw.predict(duplicate, &ws);
  EXPECT_EQ(tie.distance, 0.0);
  EXPECT_EQ(tie.label, train.labels[17]);
  // Both decisions occur, and the search really prunes (most templates never get a full DP).
  EXPECT_GT(rejected, 0);
  EXPECT_GT(accepted, 0);
  EXPECT_GT(pruned, 10 * computed);
}
