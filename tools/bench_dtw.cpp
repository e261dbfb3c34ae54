// Benchmark of the dynamic-gesture classifiers' prediction time (thesis Table 5.2 reports
// 189 ms per 20 ND-DTW predictions and 1668 ms per 20 DHMM predictions, i.e. ~9.5 ms and
// ~83 ms each, in GRT).
//
// Data: synthetic gesture-like samples (synthetic_gestures.h), 10 classes, 30 frames x 21
// dimensions, radius 0.25, no smoothing (the DTW then works on the full 30 x 30 band; the
// thesis' smoothing factor 5 shrinks it to 6 x 6, reported separately). Models: 10 templates
// (one medoid per class) and 100 templates (every training sample).
//
// For each model it times 1000 queries 21 times and prints the median microseconds per
// prediction, for the exhaustive banded DTW and for the pruned search (LB_Keogh ordering and
// pruning, early abandoning), and checks that both give the identical label and distance for
// every query.
//
// Usage: bench_dtw [--runs N] [--queries N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sign_hand/dynamic/dhmm_classifier.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/dynamic/synthetic_gestures.h"

namespace core = sign_hand::core;

namespace {

using Clock = std::chrono::steady_clock;

struct Split {
  core::GestureDataset train;
  std::vector<core::TimeSeries> queries;
};

// Same prototypes for training and queries: one generated set, split per class.
Split makeData(int train_per_class, int queries_per_class) {
  core::SyntheticGestureOptions o;
  o.classes = 10;
  o.samples_per_class = train_per_class + queries_per_class;
  o.dims = 21;
  o.min_length = 30;
  o.max_length = 30;
  o.seed = 2018;
  const core::GestureDataset all = core::makeSyntheticGestures(o);
  Split s;
  s.train.feature_name = all.feature_name;
  s.train.dimension = all.dimension;
  s.train.class_names = all.class_names;
  std::vector<int> seen(all.class_names.size(), 0);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const int c = all.labels[i];
    if (seen[c]++ < train_per_class)
      s.train.add(all.samples[i], c);
    else
      s.queries.push_back(all.samples[i]);
  }
  return s;
}

template <typename F>
double medianMicrosPerCall(int runs, int calls, F&& f) {
  std::vector<double> per_call;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    for (int i = 0; i < calls; ++i) f(i);
    const std::chrono::duration<double, std::micro> us = Clock::now() - start;
    per_call.push_back(us.count() / calls);
  }
  std::nth_element(per_call.begin(), per_call.begin() + runs / 2, per_call.end());
  return per_call[runs / 2];
}

volatile double g_sink = 0.0;  // keeps the timed predictions from being optimised away

void benchDtw(const Split& data, const core::DtwOptions& options, const std::string& tag, int runs, int queries) {
  core::DtwClassifier dtw(options);
  dtw.train(data.train);
  core::DtwWorkspace ws;
  const int n = static_cast<int>(data.queries.size());
  auto query = [&](int i) -> const core::TimeSeries& { return data.queries[i % n]; };

  int identical = 0;
  long long pruned = 0, abandoned = 0;
  for (int i = 0; i < queries; ++i) {
    const core::DtwPrediction a = dtw.predict(query(i), &ws, core::DtwSearch::kExhaustive);
    const core::DtwPrediction b = dtw.predict(query(i), &ws, core::DtwSearch::kPruned);
    if (a.label == b.label && a.distance == b.distance) ++identical;
    pruned += b.templates_pruned;
    abandoned += b.templates_abandoned;
  }
  const double exhaustive = medianMicrosPerCall(runs, queries, [&](int i) {
    g_sink = g_sink + dtw.predict(query(i), &ws, core::DtwSearch::kExhaustive).distance;
  });
  const double fast = medianMicrosPerCall(runs, queries, [&](int i) {
    g_sink = g_sink + dtw.predict(query(i), &ws, core::DtwSearch::kPruned).distance;
  });
  const int templates = dtw.templateCount();
  std::printf("dtw_exhaustive_us_%d_templates%s: %.2f\n", templates, tag.c_str(), exhaustive);
  std::printf("dtw_pruned_us_%d_templates%s: %.2f\n", templates, tag.c_str(), fast);
  std::printf("dtw_speedup_%d_templates%s: %.1f\n", templates, tag.c_str(), exhaustive / fast);
  std::printf("dtw_pruned_templates_skipped_by_bound_%d_templates%s: %.1f of %d per query\n", templates, tag.c_str(),
              static_cast<double>(pruned) / queries, templates);
  std::printf("dtw_pruned_templates_abandoned_%d_templates%s: %.1f of %d per query\n", templates, tag.c_str(),
              static_cast<double>(abandoned) / queries, templates);
  std::printf("dtw_identical_%d_templates%s: %s (%d of %d queries: same label and bit-identical distance)\n",
              templates, tag.c_str(), identical == queries ? "yes" : "NO", identical, queries);
}

void benchDhmm(const Split& data, int runs, int queries) {
  core::DhmmOptions options;  // thesis 5.6 settings (see dhmm_classifier.h)
  core::DhmmClassifier hmm(options);
  hmm.train(data.train);
  core::DhmmWorkspace ws;
  const int n = static_cast<int>(data.queries.size());
  int correct = 0;
  for (int i = 0; i < n; ++i) correct += hmm.predict(data.queries[i], &ws).label == i / (n / 10) ? 1 : 0;
  const double us = medianMicrosPerCall(runs, queries, [&](int i) {
    g_sink = g_sink + hmm.predict(data.queries[i % n], &ws).log_likelihood;
  });
  std::printf("dhmm_us_%d_classes_%d_states_%d_symbols: %.2f\n", hmm.classCount(), options.states, options.symbols, us);
  std::printf("dhmm_synthetic_accuracy: %.3f\n", static_cast<double>(correct) / n);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 21, queries = 1000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--queries") && i + 1 < argc)
      queries = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_dtw [--runs N] [--queries N]\n");
      return 2;
    }
  }
  if (runs < 1 || queries < 1) return 2;
  const Split data = makeData(10, 100);
  std::printf("# 30 frames x 21 dims, 10 classes, %zu distinct queries, median of %d runs of %d predictions\n",
              data.queries.size(), runs, queries);

  core::DtwOptions options;
  options.radius = 0.25;
  options.smoothing_factor = 1;
  options.templates = core::DtwTemplateSelection::kClassMedoid;
  benchDtw(data, options, "", runs, queries);
  options.templates = core::DtwTemplateSelection::kAllSamples;
  benchDtw(data, options, "", runs, queries);
  // The thesis' configuration: smoothing factor 5 (30 frames -> 6), one template per class.
  options.templates = core::DtwTemplateSelection::kClassMedoid;
  options.smoothing_factor = 5;
  benchDtw(data, options, "_smoothing_5", runs, queries);

  benchDhmm(data, runs, queries);
  return 0;
}
