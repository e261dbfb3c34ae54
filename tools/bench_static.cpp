// bench_static: how fast the static classifier answers, and whether the fast path gives
// libsvm's answers. An executable, not a test: timing belongs here, never in the test suite.
//
//   rosrun sign_hand bench_static --model config/models/hri.model --test hri_test.csv
//       [--block 10] [--max-speed 0.010] [--reps 21]
//   rosrun sign_hand bench_static MODEL TEST_FRAMES        (the same, positionally)
//
// The test frames go through the training pre-processing (validate, gate, block average) to
// refined frames; then, per refined frame, each path is timed over the whole set, `reps`
// times, and the median per-sample time reported:
//   (a) fast_prob:    feature + fast SVM with probabilities (the classifier node's path)
//   (b) fast_label:   feature + fast SVM, label only (one-vs-one vote)
//   (c) libsvm_prob:  feature + scaling + svm_predict_probability
//   (d) libsvm_label: feature + scaling + svm_predict
// and the feature alone. It checks that (a) and (c) agree on every label and reports the
// largest probability difference, and that (b) and (d) agree.
#include <svm.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/svm_classifier.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/features/posture_feature.h"
#include "tool_cli.h"

using namespace sign_hand::core;
namespace tools = sign_hand::tools;
using Clock = std::chrono::steady_clock;

namespace {

struct Args {
  std::string model = "config/models/hri.model";
  std::string test;
  PostureDatasetOptions dataset;
  int reps = 21;
};

// Median over `reps` runs of body() (one pass over n samples), in microseconds per sample.
template <typename F>
double medianMicros(int reps, std::size_t n, F&& body) {
  std::vector<double> us;
  body();  // warm caches and branch predictors
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    body();
    const auto t1 = Clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() /
                 static_cast<double>(n));
  }
  std::nth_element(us.begin(), us.begin() + us.size() / 2, us.end());
  return us[us.size() / 2];
}

// Keeps results observable so the compiler cannot drop the work being timed.
volatile double g_sink = 0.0;

int run(const Args& a) {
  const std::unique_ptr<SvmPostureClassifier> svm = SvmPostureClassifier::load(a.model);
  const std::unique_ptr<PostureFeature> feature = makePostureFeature(svm->featureName());
  const int dim = svm->featureDimension();
  const int k = svm->classCount();

  const FrameFileReadResult file = readFrameFile(a.test);
  PostureDatasetReport report;
  const RefinedPostureFrames refined =
      refinePostureFrames(file.frames, svm->classNames(), a.dataset, &report);
  const std::vector<HandFrame>& frames = refined.frames;
  const std::size_t n = frames.size();
  if (n == 0) {
    std::fprintf(stderr, "bench_static: no refined frames in %s (%s)\n", a.test.c_str(),
                 report.summary().c_str());
    return 2;
  }
  std::printf("model: %s (%d classes, %d pairs, feature %s/%d, %d support vectors)\n",
              a.model.c_str(), k, svm->fast().pairCount(), svm->featureName().c_str(), dim,
              svm->libsvmModel().l);
  std::printf("test: %s -> %zu refined frames (block %zu); %d repetitions, median reported\n",
              a.test.c_str(), n, a.dataset.block_size, a.reps);

  // ---- agreement (untimed)
  std::vector<double> f(dim), scaled(dim), libsvm_prob(k);
  std::vector<svm_node> nodes(dim + 1);
  std::size_t label_mismatch = 0, vote_mismatch = 0;
  double max_dprob = 0.0;
  for (const HandFrame& frame : frames) {
    feature->compute(frame, f.data());
    const Prediction fast = svm->predict(f.data());
    const Prediction ref = svm->predictWithLibsvm(f.data());
    if (fast.label != ref.label) ++label_mismatch;
    for (int c = 0; c < k; ++c)
      max_dprob = std::max(max_dprob, std::fabs(fast.probability[c] - ref.probability[c]));
    if (svm->predictLabel(f.data()) != svm->predictLabelWithLibsvm(f.data())) ++vote_mismatch;
  }

  // ---- timing
  const svm_model* model = &svm->libsvmModel();
  const double features_us = medianMicros(a.reps, n, [&] {
    double s = 0;
    for (const HandFrame& frame : frames) {
      feature->compute(frame, f.data());
      s += f[0];
    }
    g_sink = s;
  });
  const double fast_prob_us = medianMicros(a.reps, n, [&] {
    double s = 0;
    for (const HandFrame& frame : frames) {
      feature->compute(frame, f.data());
      const Prediction p = svm->predict(f.data());
      s += p.confidence + p.label;
    }
    g_sink = s;
  });
  const double fast_label_us = medianMicros(a.reps, n, [&] {
    double s = 0;
    for (const HandFrame& frame : frames) {
      feature->compute(frame, f.data());
      s += svm->predictLabel(f.data());
    }
    g_sink = s;
  });
  const double libsvm_prob_us = medianMicros(a.reps, n, [&] {
    double s = 0;
    for (const HandFrame& frame : frames) {
      feature->compute(frame, f.data());
      svm->scaling().apply(f.data(), scaled.data());
      toLibsvmNodes(scaled.data(), dim, nodes.data());
      s += svm_predict_probability(model, nodes.data(), libsvm_prob.data()) + libsvm_prob[0];
    }
    g_sink = s;
  });
  const double libsvm_label_us = medianMicros(a.reps, n, [&] {
    double s = 0;
    for (const HandFrame& frame : frames) {
      feature->compute(frame, f.data());
      svm->scaling().apply(f.data(), scaled.data());
      toLibsvmNodes(scaled.data(), dim, nodes.data());
      s += svm_predict(model, nodes.data());
    }
    g_sink = s;
  });

  std::printf("features_us_per_sample: %.4f\n", features_us);
  std::printf("fast_prob_us_per_sample: %.4f\n", fast_prob_us);
  std::printf("fast_label_us_per_sample: %.4f\n", fast_label_us);
  std::printf("libsvm_prob_us_per_sample: %.4f\n", libsvm_prob_us);
  std::printf("libsvm_label_us_per_sample: %.4f\n", libsvm_label_us);
  std::printf("ratio_prob_libsvm_over_fast: %.1f\n", libsvm_prob_us / fast_prob_us);
  std::printf("ratio_label_libsvm_over_fast: %.1f\n", libsvm_label_us / fast_label_us);
  std::printf("labels_identical_prob: %s (%zu of %zu differ)\n", label_mismatch ? "no" : "yes",
              label_mismatch, n);
  std::printf("labels_identical_vote: %s (%zu of %zu differ)\n", vote_mismatch ? "no" : "yes",
              vote_mismatch, n);
  std::printf("max_abs_prob_diff: %.3g\n", max_dprob);
  return label_mismatch || vote_mismatch || max_dprob > 1e-9 ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "bench_static: the static classifier's prediction time and the fast path's "
      "agreement with libsvm",
      "bench_static");
  tools::configureApp(app);
  Args a;
  std::string model_pos, test_pos;
  app.add_option("--model", a.model, "model file")->capture_default_str();
  app.add_option("--test", a.test, "test frame file");
  app.add_option("MODEL", model_pos, "model file (instead of --model)");
  app.add_option("TEST", test_pos, "test frame file (instead of --test)");
  app.add_option_function<std::size_t>(
         "--block",
         [&a](std::size_t frames) {
           a.dataset.block_size = frames;
           a.dataset.block_seconds = 0.0;
         },
         "frames averaged into one sample (default: 0.08 s of frames)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-speed", a.dataset.max_speed, "static gate, m/s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--reps", a.reps, "timed runs (median)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto check = [&] {
    if (!model_pos.empty()) a.model = model_pos;
    if (!test_pos.empty()) a.test = test_pos;
    if (a.test.empty()) throw tools::UsageError("a test frame file is required (--test or TEST)");
  };
  return tools::runTool(app, argc, argv, check, [&] { return run(a); });
}
