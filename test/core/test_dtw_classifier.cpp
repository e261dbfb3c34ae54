// The ND-DTW gesture classifier: exact pruning, template selection, rejection thresholds,
// normalisation modes, and the model file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/dynamic/dtw_band.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/dynamic/dtw_distance.h"
#include "sign_hand/sim/synthetic_gestures.h"
#include "test_model_text.h"
#include "test_util.h"

namespace core = sign_hand::core;

using sign_hand::test::readAll;
using sign_hand::test::tempPath;

namespace {

core::GestureDataset dataset(int classes, int per_class, std::uint32_t seed, int dims = 21) {
  sign_hand::sim::SyntheticGestureOptions o;
  o.classes = classes;
  o.samples_per_class = per_class;
  o.dims = dims;
  o.seed = seed;
  return sign_hand::sim::makeSyntheticGestures(o);
}

// Fresh queries: the same prototypes (same seed) with more samples, the extra ones unseen.
std::vector<core::TimeSeries> queries(int classes, int per_class, std::uint32_t seed,
                                      int dims = 21) {
  const core::GestureDataset more = dataset(classes, per_class + 20, seed, dims);
  std::vector<core::TimeSeries> out;
  std::vector<int> seen(classes, 0);
  for (std::size_t i = 0; i < more.size(); ++i)
    if (seen[more.labels[i]]++ >= per_class) out.push_back(more.samples[i]);
  // And some that belong to no class.
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int q = 0; q < 20; ++q) {
    core::TimeSeries s(20 + q, dims);
    for (double& v : s.data) v = g(rng);
    out.push_back(s);
  }
  return out;
}

// Brute-force distance between two series as the classifier defines it.
double referenceDistance(const core::DtwClassifier& dtw, const core::TimeSeries& query_raw,
                         const core::TimeSeries& tmpl) {
  const core::TimeSeries q = dtw.prepare(query_raw);
  std::vector<double> pq, pt;
  core::padFrames(q.data.data(), q.length(), q.dims, &pq);
  core::padFrames(tmpl.data.data(), tmpl.length(), tmpl.dims, &pt);
  core::DtwRows rows;
  const double raw = core::dtwDistance(
      pq.data(), pt.data(), core::paddedStride(q.dims),
      core::sakoeChibaBand(q.length(), tmpl.length(), dtw.options().radius), &rows);
  return dtw.options().cost_scale == core::DtwCostScale::kTotal
             ? raw
             : raw / (q.length() + tmpl.length());
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(DtwClassifier, PrunedSearchIsIdenticalToExhaustive) {
  struct Case {
    core::DtwTemplateSelection templates;
    int smoothing;
    core::SeriesNormalisation normalisation;
    core::DtwCostScale scale;
  };
  const Case cases[] = {
      {core::DtwTemplateSelection::kClassMedoid, 1, core::SeriesNormalisation::kNone,
       core::DtwCostScale::kTotalOverLengths},
      {core::DtwTemplateSelection::kAllSamples, 1, core::SeriesNormalisation::kNone,
       core::DtwCostScale::kTotalOverLengths},
      {core::DtwTemplateSelection::kAllSamples, 1, core::SeriesNormalisation::kNone,
       core::DtwCostScale::kTotal},
      {core::DtwTemplateSelection::kAllSamples, 5, core::SeriesNormalisation::kOffsetFirstFrame,
       core::DtwCostScale::kTotalOverLengths},
      {core::DtwTemplateSelection::kAllSamples, 2, core::SeriesNormalisation::kZNormalise,
       core::DtwCostScale::kTotal},
  };
  const core::GestureDataset train = dataset(10, 10, 21);
  const std::vector<core::TimeSeries> qs = queries(10, 10, 21);
  for (const Case& c : cases) {
    core::DtwOptions o;
    o.templates = c.templates;
    o.smoothing_factor = c.smoothing;
    o.normalisation = c.normalisation;
    o.cost_scale = c.scale;
    core::DtwClassifier dtw(o);
    dtw.train(train);
    EXPECT_EQ(dtw.templateCount(),
              c.templates == core::DtwTemplateSelection::kClassMedoid ? 10 : 100);
    core::DtwWorkspace ws;
    int pruned = 0;
    for (const core::TimeSeries& q : qs) {
      const core::DtwPrediction a = dtw.predict(q, &ws, core::DtwSearch::kExhaustive);
      const core::DtwPrediction b = dtw.predict(q, &ws, core::DtwSearch::kPruned);
      ASSERT_EQ(a.label, b.label);
      ASSERT_EQ(a.distance, b.distance);  // bit-identical
      ASSERT_EQ(a.rejected, b.rejected);
      ASSERT_EQ(a.confidence, b.confidence);
      pruned += b.templates_pruned + b.templates_abandoned;
      for (int k = 0; k < a.class_count; ++k) {
        ASSERT_TRUE(a.class_distance_exact[k]);
        if (b.class_distance_exact[k])
          ASSERT_EQ(b.class_distance[k], a.class_distance[k]);
        else
          ASSERT_LE(b.class_distance[k], a.class_distance[k] * (1 + 1e-9));
      }
      // The exhaustive distances are the brute-force ones.
      double best = std::numeric_limits<double>::infinity();
      for (int t = 0; t < dtw.templateCount(); ++t)
        best = std::min(best, referenceDistance(dtw, q, dtw.templateSeries(t)));
      ASSERT_NEAR(a.distance, best, 1e-12 * std::max(1.0, best));
    }
    EXPECT_GT(pruned, static_cast<int>(qs.size()));  // the pruning actually prunes
  }
}

TEST(DtwClassifier, ManyRandomQueriesAgainstTenAndHundredTemplates) {
  for (auto selection :
       {core::DtwTemplateSelection::kClassMedoid, core::DtwTemplateSelection::kAllSamples}) {
    core::DtwOptions o;
    o.templates = selection;
    o.smoothing_factor = 1;
    core::DtwClassifier dtw(o);
    dtw.train(dataset(10, 10, 99, 21));
    std::mt19937 rng(4);
    std::normal_distribution<double> g(0.0, 0.7);
    std::uniform_int_distribution<int> len(10, 40);
    core::DtwWorkspace ws;
    for (int q = 0; q < 300; ++q) {
      // Random walks near a random template: close calls, where pruning mistakes would show.
      core::TimeSeries s = dtw.templateSeries(q % dtw.templateCount());
      for (double& v : s.data) v += g(rng);
      if (q % 3 == 0)
        s = core::TimeSeries(len(rng), 21),
        std::generate(s.data.begin(), s.data.end(), [&] { return g(rng); });
      const core::DtwPrediction a = dtw.predict(s, &ws, core::DtwSearch::kExhaustive);
      const core::DtwPrediction b = dtw.predict(s, &ws, core::DtwSearch::kPruned);
      ASSERT_EQ(a.label, b.label);
      ASSERT_EQ(a.distance, b.distance);
    }
  }
}

// Pruned and exhaustive search agree on every instruction set the machine has, and all
// instruction sets agree with each other, on 10 and 100 templates of unequal lengths (25..30
// frames) and queries of other lengths.
TEST(DtwClassifier, EveryInstructionSetGivesTheSamePredictions) {
  std::vector<std::string> isas;
  for (const char* isa : {"sse2", "avx2", "avx512", "portable"})
    if (core::useDtwInstructionSet(isa)) isas.push_back(isa);
  ASSERT_FALSE(isas.empty());
  const core::GestureDataset train = dataset(10, 10, 77);
  const std::vector<core::TimeSeries> qs = queries(10, 10, 77);
  for (auto selection :
       {core::DtwTemplateSelection::kClassMedoid, core::DtwTemplateSelection::kAllSamples}) {
    core::DtwOptions o;
    o.templates = selection;
    o.smoothing_factor = 1;
    std::vector<double> first;
    for (std::size_t s = 0; s < isas.size(); ++s) {
      ASSERT_TRUE(core::useDtwInstructionSet(isas[s]));
      core::DtwClassifier dtw(o);
      dtw.train(train);
      core::DtwWorkspace ws;
      std::vector<double> got;
      for (const core::TimeSeries& q : qs) {
        const core::DtwPrediction a = dtw.predict(q, &ws, core::DtwSearch::kExhaustive);
        const core::DtwPrediction b = dtw.predict(q, &ws, core::DtwSearch::kPruned);
        ASSERT_EQ(a.label, b.label) << isas[s];
        ASSERT_EQ(a.distance, b.distance) << isas[s];
        got.push_back(a.label);
        got.push_back(a.distance);
        for (int c = 0; c < a.class_count; ++c) got.push_back(a.class_distance[c]);
      }
      for (int c = 0; c < dtw.classCount(); ++c) got.push_back(dtw.classThreshold(c));
      if (s == 0)
        first = got;
      else
        ASSERT_EQ(got, first) << isas[s] << " vs " << isas[0];
    }
  }
  core::useDtwInstructionSet("best");
}

TEST(DtwClassifier, RecognisesUnseenSamplesOfItsClasses) {
  core::DtwClassifier dtw;  // thesis settings: radius 0.25, smoothing 5, medoid templates
  dtw.train(dataset(10, 10, 5));
  const core::GestureDataset more = dataset(10, 30, 5);
  int correct = 0, total = 0;
  std::vector<int> seen(10, 0);
  for (std::size_t i = 0; i < more.size(); ++i) {
    if (seen[more.labels[i]]++ < 10) continue;
    correct += dtw.predict(more.samples[i]).label == more.labels[i];
    ++total;
  }
  EXPECT_GE(correct, total * 9 / 10);
}

TEST(DtwClassifier, MedoidTemplateHasTheLeastTotalDistance) {
  core::DtwOptions o;
  o.smoothing_factor = 1;
  const core::GestureDataset data = dataset(3, 7, 31);
  core::DtwClassifier dtw(o);
  dtw.train(data);
  ASSERT_EQ(dtw.templateCount(), 3);
  for (int c = 0; c < 3; ++c) {
    const std::vector<int> members = data.classSamples(c);
    int best = -1;
    double best_sum = 0.0;
    std::vector<double> to_best;
    for (int j : members) {
      double sum = 0.0;
      std::vector<double> d;
      for (int i : members)
        if (i != j) {
          d.push_back(referenceDistance(dtw, data.samples[i], dtw.prepare(data.samples[j])));
          sum += d.back();
        }
      if (best < 0 || sum < best_sum) best = j, best_sum = sum, to_best = d;
    }
    EXPECT_EQ(dtw.templateLabel(c), c);
    EXPECT_EQ(dtw.templateSource(c), best);
    // GRT's threshold: mean + gamma * sample deviation of the distances to the medoid.
    double mu = 0.0;
    for (double v : to_best) mu += v / to_best.size();
    double var = 0.0;
    for (double v : to_best) var += (v - mu) * (v - mu);
    const double sigma = std::sqrt(var / (to_best.size() - 1));
    EXPECT_NEAR(dtw.classMeanDistance(c), mu, 1e-12);
    EXPECT_NEAR(dtw.classDistanceDeviation(c), sigma, 1e-12);
    EXPECT_NEAR(dtw.classThreshold(c), mu + 0.25 * sigma, 1e-12);
  }
}

TEST(DtwClassifier, AllSamplesThresholdsUseNearestOtherSample) {
  core::DtwOptions o;
  o.smoothing_factor = 1;
  o.templates = core::DtwTemplateSelection::kAllSamples;
  o.rejection_gamma = 2.0;
  const core::GestureDataset data = dataset(2, 5, 8);
  core::DtwClassifier dtw(o);
  dtw.train(data);
  ASSERT_EQ(dtw.templateCount(), 10);
  for (int c = 0; c < 2; ++c) {
    const std::vector<int> members = data.classSamples(c);
    std::vector<double> nearest;
    for (int i : members) {
      double best = std::numeric_limits<double>::infinity();
      for (int j : members)
        if (i != j)
          best =
              std::min(best, referenceDistance(dtw, data.samples[i], dtw.prepare(data.samples[j])));
      nearest.push_back(best);
    }
    double mu = 0.0, var = 0.0;
    for (double v : nearest) mu += v / nearest.size();
    for (double v : nearest) var += (v - mu) * (v - mu);
    EXPECT_NEAR(dtw.classThreshold(c), mu + 2.0 * std::sqrt(var / (nearest.size() - 1)), 1e-12);
  }
}

TEST(DtwClassifier, RejectsWhatIsFarFromEveryClass) {
  core::DtwClassifier dtw;
  dtw.train(dataset(4, 8, 17));
  // The training sample a template was chosen from matches it exactly.
  const core::GestureDataset data = dataset(4, 8, 17);
  const core::DtwPrediction own = dtw.predict(data.samples[dtw.templateSource(0)]);
  EXPECT_EQ(own.label, 0);
  EXPECT_EQ(own.distance, 0.0);
  EXPECT_EQ(own.confidence, 1.0);
  EXPECT_FALSE(own.rejected);
  // Something far away is rejected, with a confidence under one half.
  core::TimeSeries far(30, 21);
  for (double& v : far.data) v = 10.0;
  const core::DtwPrediction p = dtw.predict(far);
  EXPECT_TRUE(p.rejected);
  EXPECT_GT(p.distance, p.threshold);
  EXPECT_LT(p.confidence, 0.5);
  EXPECT_NEAR(p.confidence, std::exp2(-p.distance / p.threshold), 1e-15);
  // Null rejection off: the nearest class is taken anyway.
  dtw.setNullRejection(false);
  EXPECT_FALSE(dtw.predict(far).rejected);
  // A larger gamma raises every threshold by gamma * sigma.
  const double before = dtw.classThreshold(1);
  dtw.setRejectionGamma(3.25);
  EXPECT_NEAR(dtw.classThreshold(1), before + 3.0 * dtw.classDistanceDeviation(1), 1e-12);
}

TEST(DtwClassifier, NormalisationModes) {
  const core::GestureDataset data = dataset(3, 5, 41);
  core::TimeSeries shifted = data.samples[0];  // class 0, shifted and scaled
  core::TimeSeries scaled = data.samples[0];
  for (int t = 0; t < shifted.length(); ++t)
    for (int k = 0; k < 21; ++k) {
      shifted.frame(t)[k] += 3.0 + k;
      scaled.frame(t)[k] = 2.5 * scaled.frame(t)[k] - 1.0;
    }
  core::DtwOptions o;
  o.smoothing_factor = 1;
  o.templates = core::DtwTemplateSelection::kAllSamples;

  o.normalisation = core::SeriesNormalisation::kNone;
  core::DtwClassifier none(o);
  none.train(data);
  EXPECT_GT(none.predict(shifted).distance, 1.0);

  o.normalisation = core::SeriesNormalisation::kOffsetFirstFrame;
  core::DtwClassifier offset(o);
  offset.train(data);
  const core::DtwPrediction po = offset.predict(shifted);
  EXPECT_EQ(po.label, 0);
  EXPECT_NEAR(po.distance, 0.0, 1e-12);
  // Offset templates start at the origin.
  for (int k = 0; k < 21; ++k) EXPECT_EQ(offset.templateSeries(3).frame(0)[k], 0.0);

  o.normalisation = core::SeriesNormalisation::kZNormalise;
  core::DtwClassifier z(o);
  z.train(data);
  const core::DtwPrediction pz = z.predict(scaled);
  EXPECT_EQ(pz.label, 0);
  EXPECT_NEAR(pz.distance, 0.0, 1e-9);
  const core::TimeSeries t = z.templateSeries(0);
  for (int k = 0; k < 21; ++k) {
    double mean = 0.0, var = 0.0;
    for (int i = 0; i < t.length(); ++i) mean += t.frame(i)[k] / t.length();
    for (int i = 0; i < t.length(); ++i) var += (t.frame(i)[k] - mean) * (t.frame(i)[k] - mean);
    EXPECT_NEAR(mean, 0.0, 1e-12);
    EXPECT_NEAR(var / (t.length() - 1), 1.0, 1e-9);
  }
}

TEST(DtwClassifier, RefusesUnusableInput) {
  core::DtwClassifier dtw;
  EXPECT_THROW(dtw.predict(core::TimeSeries(30, 21)), std::logic_error);
  EXPECT_THROW(dtw.save(tempPath("untrained")), std::logic_error);
  core::GestureDataset one_each = dataset(3, 1, 2);
  EXPECT_THROW(dtw.train(one_each), std::invalid_argument);
  core::GestureDataset nan = dataset(3, 3, 2);
  nan.samples[4].data[7] = std::nan("");
  EXPECT_THROW(dtw.train(nan), std::invalid_argument);
  core::GestureDataset wrong = dataset(3, 3, 2);
  wrong.samples[1].dims = 20;
  EXPECT_THROW(dtw.train(wrong), std::invalid_argument);

  dtw.train(dataset(3, 3, 2));
  EXPECT_THROW(dtw.predict(core::TimeSeries(30, 20)), std::invalid_argument);
  EXPECT_THROW(dtw.predict(core::TimeSeries(0, 21)), std::invalid_argument);
  core::TimeSeries bad(30, 21);
  bad.data[100] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(dtw.predict(bad), std::invalid_argument);

  core::DtwOptions o;
  o.radius = 1.5;
  EXPECT_THROW(core::DtwClassifier{o}, std::invalid_argument);
  o.radius = 0.25;
  o.smoothing_factor = 0;
  EXPECT_THROW(core::DtwClassifier{o}, std::invalid_argument);
}

TEST(DtwClassifier, WorkspaceFollowsModelAndQueryLength) {
  core::DtwOptions o;
  o.smoothing_factor = 1;
  core::DtwClassifier a(o), b(o);
  a.train(dataset(3, 4, 61));
  b.train(dataset(3, 4, 62));
  const std::vector<core::TimeSeries> qs = queries(3, 4, 61);
  core::DtwWorkspace shared;
  for (const core::TimeSeries& q : qs) {
    // One workspace used alternately by two models and for queries of varying length.
    EXPECT_EQ(a.predict(q, &shared).distance, a.predict(q).distance);
    EXPECT_EQ(b.predict(q, &shared).distance, b.predict(q).distance);
  }
}

TEST(DtwClassifier, WorkspaceKeepsSeveralQueryLengths) {
  // More lengths (20, then random ones) than the workspace keeps (16), revisited out of
  // order: evicted and kept lengths give what a fresh workspace gives, pruned and exhaustive
  // alike.
  core::DtwOptions o;
  o.smoothing_factor = 1;
  o.templates = core::DtwTemplateSelection::kAllSamples;
  core::DtwClassifier dtw(o);
  dtw.train(dataset(4, 5, 63));
  std::mt19937 rng(64);
  std::normal_distribution<double> g(0.0, 0.5);
  std::uniform_int_distribution<int> len(5, 24);
  core::DtwWorkspace shared;
  for (int i = 0; i < 120; ++i) {
    core::TimeSeries q(i < 40 ? 5 + i % 20 : len(rng), 21);  // 20 lengths
    for (double& v : q.data) v = g(rng);
    for (auto search : {core::DtwSearch::kPruned, core::DtwSearch::kExhaustive}) {
      const core::DtwPrediction a = dtw.predict(q, &shared, search), b = dtw.predict(q, search);
      ASSERT_EQ(a.label, b.label) << "length " << q.length();
      ASSERT_EQ(a.distance, b.distance) << "length " << q.length();
    }
  }
}

TEST(DtwModelFile, RoundTripGivesIdenticalPredictions) {
  for (auto selection :
       {core::DtwTemplateSelection::kClassMedoid, core::DtwTemplateSelection::kAllSamples})
    for (auto norm :
         {core::SeriesNormalisation::kNone, core::SeriesNormalisation::kOffsetFirstFrame,
          core::SeriesNormalisation::kZNormalise}) {
      core::DtwOptions o;
      o.templates = selection;
      o.normalisation = norm;
      o.radius = 0.3;
      o.smoothing_factor = 3;
      o.rejection_gamma = 1.5;
      core::DtwClassifier dtw(o);
      core::GestureDataset data = dataset(4, 5, 77);
      data.feature_name = "gesture_directions_21d";
      dtw.train(data);
      const std::string path = tempPath("roundtrip.model");
      dtw.save(path);
      const core::DtwClassifier back =
          core::DtwClassifier::load(path, {"gesture_directions_21d", 21, data.class_names, 4});
      EXPECT_EQ(back.templateCount(), dtw.templateCount());
      EXPECT_EQ(back.options().smoothing_factor, 3);
      EXPECT_EQ(back.options().normalisation, norm);
      EXPECT_EQ(back.options().templates, selection);
      for (const core::TimeSeries& q : queries(4, 5, 77)) {
        const core::DtwPrediction a = dtw.predict(q), b = back.predict(q);
        ASSERT_EQ(a.label, b.label);
        ASSERT_EQ(a.distance, b.distance);
        ASSERT_EQ(a.threshold, b.threshold);
        ASSERT_EQ(a.rejected, b.rejected);
      }
      std::remove(path.c_str());
    }
}

TEST(DtwModelFile, EveryDefectIsReportedWithFileAndLine) {
  core::DtwClassifier dtw;
  core::GestureDataset data = dataset(3, 4, 3);
  data.feature_name = "gesture_directions_21d";
  dtw.train(data);
  const std::string good_path = tempPath("good.model");
  dtw.save(good_path);
  const std::string good = readAll(good_path);

  // Replaces the first line starting with `key` (after `after`, if given) by `line`.
  auto edit = [&good](const std::string& key, const std::string& line,
                      const std::string& after = "") {
    std::istringstream in(good);
    std::string out, l;
    bool armed = after.empty(), done = false;
    while (std::getline(in, l)) {
      if (!armed && l.rfind(after, 0) == 0) armed = true;
      if (armed && !done && l.rfind(key, 0) == 0) {
        done = true;
        if (!line.empty()) out += line + "\n";
        continue;
      }
      out += l + "\n";
    }
    EXPECT_TRUE(done) << key;
    return sign_hand::test::resealedModel(out);
  };
  // The first template value replaced by "nan", the count kept.
  std::string nanFrame = good;
  {
    const std::size_t at = nanFrame.find("\nframes ") + 8;
    nanFrame.replace(at, nanFrame.find(' ', at) - at, "nan");
    nanFrame = sign_hand::test::resealedModel(nanFrame);
  }
  struct Defect {
    std::string name, text, message;
    core::ModelExpectation expect;
  };
  const std::vector<Defect> defects = {
      {"wrong type",
       edit("type", "type svm_linear_ovo"),
       ":5: [model] model type 'svm_linear_ovo' is not nd_dtw",
       {}},
      {"bad version",
       edit("sign_hand_model", "sign_hand_model 3"),
       ":1: unsupported model file version 3",
       {}},
      {"truncated", good.substr(0, good.rfind("[end]")), "truncated: no [end] line", {}},
      {"dimension zero",
       edit("dimension", "dimension 0"),
       "[feature] 'dimension' = 0 is outside",
       {}},
      {"names vs count",
       edit("names", "names g0 g1"),
       "[classes] count is 3 but 2 names are listed",
       {}},
      {"duplicate names",
       edit("names", "names g0 g1 g1"),
       "[classes] a class name is listed twice",
       {}},
      {"radius", edit("radius", "radius 1.5"), "[dtw] radius must be within [0, 1]", {}},
      {"normalisation",
       edit("normalisation", "normalisation minmax"),
       "[dtw] unknown series normalisation 'minmax'",
       {}},
      {"selection",
       edit("templates", "templates some"),
       "[dtw] unknown template selection 'some'",
       {}},
      {"cost scale", edit("cost_scale", "cost_scale mean"), "[dtw] unknown cost scale 'mean'", {}},
      {"threshold count",
       edit("threshold", "threshold 1 2"),
       "[rejection] 'threshold' needs 3 values, has 2",
       {}},
      {"threshold value",
       edit("threshold", "threshold 1 2 3"),
       "is not mean + gamma * deviation",
       {}},
      {"negative deviation",
       edit("distance_deviation", "distance_deviation -1 0 0"),
       "must be non-negative",
       {}},
      {"missing template",
       edit("[template_2]", "[template_x]"),
       "missing section [template_2]",
       {}},
      {"template class",
       edit("class", "class nope", "[template_1]"),
       "[template_1] unknown class 'nope'",
       {}},
      {"medoid twice",
       edit("class", "class g0", "[template_1]"),
       "class_medoid models need exactly one template",
       {}},
      {"frame count",
       edit("length", "length 2", "[template_0]"),
       "[template_0] 'frames' needs 42 values",
       {}},
      {"nan frame", nanFrame, "[template_0] 'frames' value 1 'nan' is not a finite number", {}},
      {"feature name",
       good,
       "model was trained on feature 'gesture_directions_21d', expected 'other'",
       {"other", 0, {}, 0}},
      {"feature dim", good, "model feature dimension 21, expected 9", {"", 9, {}, 0}},
      {"class count", good, "model has 3 classes, expected 10", {"", 0, {}, 10}},
      {"class names", good, "model classes differ", {"", 0, {"a", "b", "c"}, 0}},
  };
  for (const Defect& d : defects) {
    SCOPED_TRACE(d.name);
    const std::string path = tempPath("defect.model");
    writeText(path, d.text);
    try {
      core::DtwClassifier::load(path, d.expect);
      ADD_FAILURE() << "loaded a defective model";
    } catch (const core::ModelFileError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
      EXPECT_NE(what.find(d.message), std::string::npos) << what;
    }
    std::remove(path.c_str());
  }
  EXPECT_THROW(core::DtwClassifier::load(tempPath("missing.model")), core::ModelFileError);
  std::remove(good_path.c_str());
}

// Per-class rejection coefficients (the spotting calibration's, eval/spotting_calibration.h):
// each class's threshold is its own mean + gamma_c * deviation, they survive the model file,
// and one gamma for all (the node's gesture_rejection_gamma) replaces them.
TEST(DtwModelFile, PerClassGammasSetEachThresholdAndSurviveTheFile) {
  core::DtwOptions o;
  o.templates = core::DtwTemplateSelection::kAllSamples;
  core::DtwClassifier dtw(o);
  core::GestureDataset data = dataset(3, 5, 21);
  data.feature_name = "gesture_directions_21d";
  dtw.train(data);
  const std::vector<double> gamma = {0.5, 2.0, -0.25};
  dtw.setClassRejectionGammas(gamma);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(dtw.classRejectionGamma(c), gamma[c]);
    EXPECT_DOUBLE_EQ(
        dtw.classThreshold(c),
        std::max(0.0, dtw.classMeanDistance(c) + gamma[c] * dtw.classDistanceDeviation(c)));
  }
  const std::string path = tempPath("class_gamma.model");
  dtw.save(path);
  EXPECT_NE(readAll(path).find("class_gamma "), std::string::npos);
  const core::DtwClassifier back = core::DtwClassifier::load(path);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(back.classRejectionGamma(c), gamma[c]);
    EXPECT_EQ(back.classThreshold(c), dtw.classThreshold(c));
  }
  for (const core::TimeSeries& q : queries(3, 5, 21)) {
    const core::DtwPrediction a = dtw.predict(q), b = back.predict(q);
    ASSERT_EQ(a.rejected, b.rejected);
    ASSERT_EQ(a.threshold, b.threshold);
  }
  // A threshold that does not follow its class's gamma is a corrupt file.
  std::string text = readAll(path);
  const std::size_t at = text.find("class_gamma 0.5");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("class_gamma 0.5").size(), "class_gamma 0.75");
  writeText(path, sign_hand::test::resealedModel(text));
  try {
    core::DtwClassifier::load(path);
    ADD_FAILURE() << "a threshold off its class gamma was accepted";
  } catch (const core::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("is not mean + gamma * deviation"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());

  core::DtwClassifier uniform = back;
  uniform.setRejectionGamma(1.0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(uniform.classRejectionGamma(c), 1.0);
  EXPECT_THROW(uniform.setClassRejectionGammas({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(uniform.setClassRejectionGammas({1.0, 2.0, std::nan("")}), std::invalid_argument);
  // Training again starts from the options' one gamma.
  uniform.setClassRejectionGammas(gamma);
  uniform.train(data);
  EXPECT_EQ(uniform.classRejectionGamma(0), uniform.options().rejection_gamma);
}
