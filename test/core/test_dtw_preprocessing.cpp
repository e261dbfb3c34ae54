// The DTW's per-sample pre-processing for data from elsewhere (issue 10, item 5): centring
// and scaling by the extent, z-normalisation, resampling to a fixed length, both in the model
// file, and their choice by cross-validation when no option is given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/dynamic/dtw_model_selection.h"
#include "sign_hand/dynamic/time_series.h"
#include "sign_hand/sim/synthetic_gestures.h"
#include "test_util.h"

namespace core = sign_hand::core;

using sign_hand::test::tempPath;

namespace {

core::TimeSeries randomSeries(int length, int dims, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  core::TimeSeries s(length, dims);
  for (double& v : s.data) v = g(rng);
  return s;
}

// Every value v -> scale * v + shift[k] (k the dimension).
core::TimeSeries moved(const core::TimeSeries& s, double scale, const std::vector<double>& shift) {
  core::TimeSeries out = s;
  for (int t = 0; t < s.length(); ++t)
    for (int k = 0; k < s.dims; ++k) out.frame(t)[k] = scale * s.frame(t)[k] + shift[k];
  return out;
}

core::GestureDataset dataset(int classes, int per_class, std::uint32_t seed) {
  sign_hand::sim::SyntheticGestureOptions o;
  o.classes = classes;
  o.samples_per_class = per_class;
  o.dims = 3;
  o.seed = seed;
  return sign_hand::sim::makeSyntheticGestures(o);
}

// Two classes performed in two ways each (from three synthetic ways of moving): a = way 0 or
// way 1; b = way 1 moved by 0.6 in every dimension, or way 2. One medoid can stand for one way
// only, so every sample a template is clearly better.
core::GestureDataset twoWays(int per_way, std::uint32_t seed) {
  const core::GestureDataset three = dataset(3, per_way, seed);
  core::GestureDataset two_ways;
  two_ways.feature_name = three.feature_name;
  two_ways.dimension = three.dimension;
  two_ways.class_names = {"a", "b"};
  for (std::size_t i = 0; i < three.size(); ++i) {
    const int way = three.labels[i];
    if (way == 0) two_ways.add(three.samples[i], 0);
    if (way == 2) two_ways.add(three.samples[i], 1);
    if (way == 1 && i % 2 == 0) two_ways.add(three.samples[i], 0);
    if (way == 1 && i % 2 == 1) two_ways.add(moved(three.samples[i], 1.0, {0.6, 0.6, 0.6}), 1);
  }
  return two_ways;
}

}  // namespace

TEST(DtwPreprocessing, CentreExtentIsFreeOfPositionAndSize) {
  const core::TimeSeries s = randomSeries(25, 3, 1);
  core::TimeSeries a = s;
  core::normaliseSeries(core::SeriesNormalisation::kCentreExtent, &a);
  // Mean 0 in every dimension; the largest range is exactly 1; the shape (ratios) is kept.
  double widest = 0.0;
  for (int k = 0; k < 3; ++k) {
    double mean = 0.0, lo = 1e300, hi = -1e300;
    for (int t = 0; t < a.length(); ++t) {
      mean += a.frame(t)[k];
      lo = std::min(lo, a.frame(t)[k]);
      hi = std::max(hi, a.frame(t)[k]);
    }
    EXPECT_NEAR(mean / a.length(), 0.0, 1e-14);
    widest = std::max(widest, hi - lo);
  }
  EXPECT_NEAR(widest, 1.0, 1e-14);
  const double ratio = (s.frame(3)[1] - s.frame(7)[1]) / (s.frame(3)[0] - s.frame(7)[0]);
  EXPECT_NEAR((a.frame(3)[1] - a.frame(7)[1]) / (a.frame(3)[0] - a.frame(7)[0]), ratio, 1e-9);
  // Translated and scaled (millimetres instead of metres, elsewhere in the room): the same.
  for (double scale : {1000.0, 0.01, 3.5}) {
    core::TimeSeries b = moved(s, scale, {0.3, -250.0, 12.0});
    core::normaliseSeries(core::SeriesNormalisation::kCentreExtent, &b);
    for (std::size_t i = 0; i < a.data.size(); ++i) ASSERT_NEAR(b.data[i], a.data[i], 1e-9);
  }
  // A motionless sample is only centred.
  core::TimeSeries still(5, 2);
  for (int t = 0; t < 5; ++t) still.frame(t)[0] = 4.0, still.frame(t)[1] = -1.0;
  core::normaliseSeries(core::SeriesNormalisation::kCentreExtent, &still);
  for (double v : still.data) EXPECT_EQ(v, 0.0);
}

TEST(DtwPreprocessing, ZNormaliseIsFreeOfPerDimensionOffsetAndScale) {
  const core::TimeSeries s = randomSeries(30, 4, 2);
  core::TimeSeries a = s;
  core::normaliseSeries(core::SeriesNormalisation::kZNormalise, &a);
  for (int k = 0; k < 4; ++k) {
    double mean = 0.0, var = 0.0;
    for (int t = 0; t < 30; ++t) mean += a.frame(t)[k];
    mean /= 30;
    for (int t = 0; t < 30; ++t) var += (a.frame(t)[k] - mean) * (a.frame(t)[k] - mean);
    EXPECT_NEAR(mean, 0.0, 1e-14);
    EXPECT_NEAR(var / 29, 1.0, 1e-12);
  }
  // Per-dimension scales differ here (z-normalisation removes them, centre_extent keeps them).
  core::TimeSeries b = moved(s, 1.0, {5, 6, 7, 8});
  for (int t = 0; t < 30; ++t) b.frame(t)[2] *= 40.0;
  core::normaliseSeries(core::SeriesNormalisation::kZNormalise, &b);
  for (std::size_t i = 0; i < a.data.size(); ++i) ASSERT_NEAR(b.data[i], a.data[i], 1e-9);
  for (auto n : {core::SeriesNormalisation::kZNormalise, core::SeriesNormalisation::kCentreExtent})
    EXPECT_EQ(core::parseSeriesNormalisation(core::seriesNormalisationName(n)), n);
  EXPECT_STREQ(core::seriesNormalisationName(core::SeriesNormalisation::kCentreExtent),
               "centre_extent");
}

TEST(DtwPreprocessing, ResampleInterpolatesLinearlyKeepingTheEnds) {
  core::TimeSeries s(5, 2);  // value = 10 t in dimension 0, t^2 in dimension 1
  for (int t = 0; t < 5; ++t) s.frame(t)[0] = 10.0 * t, s.frame(t)[1] = t * t;
  const core::TimeSeries r = core::resampleSeries(s, 9);
  ASSERT_EQ(r.length(), 9);
  ASSERT_EQ(r.dims, 2);
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(r.frame(i)[0], 5.0 * i);  // linear: exact
  EXPECT_EQ(r.frame(0)[1], 0.0);
  EXPECT_EQ(r.frame(8)[1], 16.0);
  EXPECT_DOUBLE_EQ(r.frame(1)[1], 0.5);  // halfway between 0 and 1
  EXPECT_DOUBLE_EQ(r.frame(3)[1], 2.5);  // halfway between 1 and 4
  EXPECT_EQ(r.frame(4)[1], 4.0);         // on an input frame
  const core::TimeSeries down = core::resampleSeries(s, 3);
  EXPECT_EQ(down.data, (std::vector<double>{0, 0, 20, 4, 40, 16}));
  const core::TimeSeries same = core::resampleSeries(s, 5);
  EXPECT_EQ(same.data, s.data);
  core::TimeSeries one(1, 2);
  one.frame(0)[0] = 3.0;
  EXPECT_EQ(core::resampleSeries(one, 4).length(), 4);
  EXPECT_EQ(core::resampleSeries(one, 4).frame(3)[0], 3.0);
  EXPECT_THROW(core::resampleSeries(s, 1), std::invalid_argument);
  EXPECT_THROW(core::resampleSeries(core::TimeSeries(), 4), std::invalid_argument);
}

TEST(DtwPreprocessing, ClassifierAppliesResamplingAndNormalisation) {
  core::DtwOptions o;
  o.resample_length = 40;
  o.normalisation = core::SeriesNormalisation::kCentreExtent;
  o.smoothing_factor = 1;
  core::DtwClassifier dtw(o);
  const core::TimeSeries s = randomSeries(23, 3, 5);
  const core::TimeSeries p = dtw.prepare(s);
  EXPECT_EQ(p.length(), 40);
  // A translated, scaled, re-timed copy is prepared to nearly the same series.
  const core::TimeSeries p2 = dtw.prepare(core::resampleSeries(moved(s, 7.0, {1, 2, 3}), 23));
  for (std::size_t i = 0; i < p.data.size(); ++i) ASSERT_NEAR(p2.data[i], p.data[i], 1e-9);
  o.resample_length = 1;
  EXPECT_THROW(core::DtwClassifier{o}, std::invalid_argument);
}

TEST(DtwPreprocessing, ModelFileKeepsNormalisationAndResampling) {
  core::DtwOptions o;
  o.resample_length = 20;
  o.normalisation = core::SeriesNormalisation::kCentreExtent;
  o.templates = core::DtwTemplateSelection::kAllSamples;
  core::DtwClassifier dtw(o);
  const core::GestureDataset data = dataset(4, 6, 3);
  dtw.train(data);
  const std::string path = tempPath("preprocessing.model");
  dtw.save(path);
  const core::DtwClassifier back = core::DtwClassifier::load(path);
  EXPECT_EQ(back.options().resample_length, 20);
  EXPECT_EQ(back.options().normalisation, core::SeriesNormalisation::kCentreExtent);
  const core::GestureDataset more = dataset(4, 9, 3);
  for (const core::TimeSeries& q : more.samples) {
    const core::DtwPrediction a = dtw.predict(q), b = back.predict(q);
    ASSERT_EQ(a.label, b.label);
    ASSERT_EQ(a.distance, b.distance);
    ASSERT_EQ(a.rejected, b.rejected);
  }
  std::remove(path.c_str());
}

// Samples whose class is their shape, each drawn at a random position and size (as people
// and devices differ): only a normalisation free of both can tell the classes apart, and the
// cross-validation must find it. Classes 0 and 1 differ only in the ratio of two dimensions'
// ranges (1 is 0 three times as tall), which z-normalisation erases and centre_extent keeps.
TEST(DtwPreprocessing, CrossValidationChoosesWhatTheDataNeeds) {
  const core::GestureDataset base = dataset(2, 24, 8);
  core::GestureDataset data;
  data.feature_name = base.feature_name;
  data.dimension = base.dimension;
  data.class_names = {"flat", "tall", "other"};
  int a = 0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    core::TimeSeries s = base.samples[i];
    if (base.labels[i] == 1) {
      if (data.classCounts()[2] < 12) data.add(s, 2);
      continue;
    }
    if (a++ % 2 == 1) {
      for (int t = 0; t < s.length(); ++t) s.frame(t)[1] *= 3.0;
      data.add(s, 1);
    } else {
      data.add(s, 0);
    }
  }
  std::vector<std::string> subjects;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> scale(0.2, 5.0), shift(-20.0, 20.0);
  for (std::size_t i = 0; i < data.size(); ++i) {
    data.samples[i] = moved(data.samples[i], scale(rng), {shift(rng), shift(rng), shift(rng)});
    subjects.push_back("s" + std::to_string(i % 4));
  }
  core::DtwOptions o;
  o.choose_normalisation = true;
  o.choose_resampling = true;
  const core::DtwSelection sel = core::selectDtwPreprocessing(data, subjects, o);
  ASSERT_FALSE(sel.empty());
  EXPECT_EQ(sel.scores.size(), 8u);  // 4 normalisations x {off, 40 frames}
  EXPECT_NE(sel.folds.find("subject-wise"), std::string::npos) << sel.folds;
  const core::DtwSelectionScore& chosen = sel.scores[sel.chosen];
  EXPECT_EQ(chosen.normalisation, core::SeriesNormalisation::kCentreExtent) << sel.str();
  for (const core::DtwSelectionScore& s : sel.scores) EXPECT_LE(s.accuracy, chosen.accuracy);
  EXPECT_LT(sel.scores[0].accuracy, chosen.accuracy);  // none/0 is worse here

  // train() applies the choice and the model file keeps it; explicit options are not chosen.
  core::DtwClassifier dtw(o);
  dtw.train(data, subjects);
  EXPECT_EQ(dtw.options().normalisation, core::SeriesNormalisation::kCentreExtent);
  EXPECT_EQ(dtw.selection().chosen, sel.chosen);
  core::DtwOptions fixed = o;
  fixed.choose_normalisation = false;
  fixed.normalisation = core::SeriesNormalisation::kZNormalise;
  const core::DtwSelection only_resampling = core::selectDtwPreprocessing(data, {}, fixed);
  ASSERT_EQ(only_resampling.scores.size(), 2u);
  EXPECT_NE(only_resampling.folds.find("stratified"), std::string::npos);
  for (const auto& s : only_resampling.scores)
    EXPECT_EQ(s.normalisation, core::SeriesNormalisation::kZNormalise);

  // The registry: no option means chosen; an explicit one is kept.
  auto made = std::get<core::DtwClassifier>(core::findClassifier("dtw").make({}));
  EXPECT_TRUE(made.options().choose_normalisation);
  EXPECT_TRUE(made.options().choose_resampling);
  EXPECT_TRUE(made.options().choose_templates);
  EXPECT_TRUE(made.options().choose_radius);
  core::ClassifierParams p;
  p.set("radius", 0.2);
  p.set("normalise", std::string("centre_extent"));
  p.set("resample", 30.0);
  p.set("templates", std::string("all"));
  made = std::get<core::DtwClassifier>(core::findClassifier("dtw").make(p));
  EXPECT_FALSE(made.options().choose_normalisation);
  EXPECT_FALSE(made.options().choose_resampling);
  EXPECT_FALSE(made.options().choose_templates);
  EXPECT_EQ(made.options().templates, core::DtwTemplateSelection::kAllSamples);
  EXPECT_EQ(made.options().normalisation, core::SeriesNormalisation::kCentreExtent);
  EXPECT_EQ(made.options().resample_length, 30);
  EXPECT_FALSE(made.options().choose_radius);
  EXPECT_EQ(made.options().radius, 0.2);
  p.set("radius", -0.5);
  EXPECT_THROW(core::findClassifier("dtw").make(p), std::invalid_argument);

  // Too few samples to cross-validate: nothing chosen, the options stay.
  const core::DtwSelection none = core::selectDtwPreprocessing(dataset(2, 2, 1), {}, o);
  EXPECT_TRUE(none.empty());
}

// Templates are chosen second, with the pre-processing already picked: every sample when a
// class is performed in two ways (one medoid can stand for only one of them), the medoid (the
// simpler model) when a class is one way of moving.
TEST(DtwPreprocessing, TemplatesAreChosenAfterThePreprocessing) {
  // a = way 0 or way 1; b = way 1 moved by 0.6 in every dimension, or way 2. a's medoid is one
  // of its ways, so a's other way is nearer to b's medoid than to it unless every sample is a
  // template (then a's way-1 samples find their own way, 0.6 nearer than b's).
  const core::GestureDataset three = dataset(3, 20, 5);
  core::GestureDataset two_ways;
  two_ways.feature_name = three.feature_name;
  two_ways.dimension = three.dimension;
  two_ways.class_names = {"a", "b"};
  for (std::size_t i = 0; i < three.size(); ++i) {
    const int way = three.labels[i];
    if (way == 0) two_ways.add(three.samples[i], 0);
    if (way == 2) two_ways.add(three.samples[i], 1);
    if (way == 1 && i % 2 == 0) two_ways.add(three.samples[i], 0);
    if (way == 1 && i % 2 == 1) two_ways.add(moved(three.samples[i], 1.0, {0.6, 0.6, 0.6}), 1);
  }
  core::DtwOptions only_templates;  // normalisation none, no resampling: as given
  only_templates.choose_templates = true;
  const core::DtwSelection sel = core::selectDtwPreprocessing(two_ways, {}, only_templates);
  ASSERT_EQ(sel.scores.size(), 2u) << sel.str();
  EXPECT_EQ(sel.scores[0].templates, core::DtwTemplateSelection::kClassMedoid);
  EXPECT_EQ(sel.scores[1].templates, core::DtwTemplateSelection::kAllSamples);
  EXPECT_EQ(sel.chosen, 1) << sel.str();
  EXPECT_GT(sel.scores[1].accuracy, sel.scores[0].accuracy);
  EXPECT_NE(sel.str().find("templates=all_samples"), std::string::npos) << sel.str();
  core::DtwClassifier dtw(only_templates);
  dtw.train(two_ways);
  EXPECT_EQ(dtw.options().templates, core::DtwTemplateSelection::kAllSamples);
  EXPECT_EQ(dtw.templateCount(), static_cast<int>(two_ways.size()));

  // One way per class: the medoid is as good, and simpler.
  const core::DtwSelection one_way =
      core::selectDtwPreprocessing(dataset(2, 16, 6), {}, only_templates);
  ASSERT_EQ(one_way.scores.size(), 2u) << one_way.str();
  EXPECT_EQ(one_way.scores[one_way.chosen].templates, core::DtwTemplateSelection::kClassMedoid)
      << one_way.str();

  // With the normalisation open too: four normalisations with medoids, then every sample with
  // the normalisations stage 1 could not tell apart.
  core::DtwOptions both = only_templates;
  both.choose_normalisation = true;
  const core::DtwSelection staged = core::selectDtwPreprocessing(two_ways, {}, both);
  ASSERT_GE(staged.scores.size(), 5u) << staged.str();
  ASSERT_LE(staged.scores.size(), 8u) << staged.str();
  double best = 0.0;
  for (int i = 0; i < 4; ++i) best = std::max(best, staged.scores[i].accuracy);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(staged.scores[i].templates, core::DtwTemplateSelection::kClassMedoid);
  // Then every sample with the normalisation of stage 1's best and of each it could not tell
  // from it (one standard error of the paired difference), each once, none far below.
  std::set<core::SeriesNormalisation> again;
  for (std::size_t i = 4; i < staged.scores.size(); ++i) {
    const core::DtwSelectionScore& s = staged.scores[i];
    EXPECT_EQ(s.templates, core::DtwTemplateSelection::kAllSamples);
    EXPECT_TRUE(again.insert(s.normalisation).second) << staged.str();
    for (int k = 0; k < 4; ++k)
      if (staged.scores[k].normalisation == s.normalisation) {
        EXPECT_GE(staged.scores[k].accuracy, best - 0.25) << staged.str();
      }
  }
  for (int k = 0; k < 4; ++k)
    if (staged.scores[k].accuracy == best) {
      EXPECT_EQ(again.count(staged.scores[k].normalisation), 1u) << staged.str();
    }
}

// Everything open (the evaluate defaults): stage 1 the normalisation with medoids at the
// recorded length; stage 2 every sample a template at each length in matched frames (0 and
// 30 x the smoothing); stage 3 the every-sample candidates again on more samples per class,
// fixed lengths first; stage 4 the warping radius, narrowest first. train() applies the radius.
TEST(DtwPreprocessing, LengthsInMatchedFramesAndRadiusAreChosen) {
  const core::GestureDataset data = twoWays(30, 5);  // 45 samples per class
  core::DtwOptions o;
  o.choose_normalisation = o.choose_resampling = o.choose_templates = o.choose_radius = true;
  o.smoothing_factor = 2;
  core::DtwSelectionOptions so;
  so.max_per_class = 15;
  so.max_per_class_templates = 45;
  const core::DtwSelection sel = core::selectDtwPreprocessing(data, {}, o, so);
  ASSERT_FALSE(sel.empty());
  std::size_t i = 0;
  for (;
       i < sel.scores.size() && sel.scores[i].templates == core::DtwTemplateSelection::kClassMedoid;
       ++i) {
    EXPECT_EQ(sel.scores[i].resample_length, 0) << sel.str();  // stage 1: lengths as recorded
    EXPECT_EQ(sel.scores[i].held_out, 30) << sel.str();
  }
  EXPECT_EQ(i, 4u) << sel.str();  // one per normalisation
  const core::DtwSelectionScore& chosen = sel.scores[sel.chosen];
  ASSERT_EQ(chosen.templates, core::DtwTemplateSelection::kAllSamples) << sel.str();
  std::set<int> lengths;
  for (; i < sel.scores.size() && sel.scores[i].held_out == 30; ++i) {
    EXPECT_EQ(sel.scores[i].templates, core::DtwTemplateSelection::kAllSamples);
    lengths.insert(sel.scores[i].resample_length);
  }
  EXPECT_EQ(lengths, (std::set<int>{0, 60})) << sel.str();  // 0 and 30 matched frames x 2
  // Stage 3: on all 90 samples, the fixed length first.
  ASSERT_LT(i, sel.scores.size()) << sel.str();
  EXPECT_EQ(sel.scores[i].held_out, 90) << sel.str();
  EXPECT_EQ(sel.scores[i].resample_length, 60) << sel.str();
  EXPECT_EQ(sel.samples, 90);
  EXPECT_EQ(chosen.held_out, 90);
  // Stage 4: the radii other than 0.25, with the pick's pre-processing; the narrowest of those
  // scoring as well as the best is chosen.
  std::set<double> radii;
  double best = 0.0;
  for (const core::DtwSelectionScore& s : sel.scores)
    if (s.held_out == 90) best = std::max(best, s.accuracy);
  for (const core::DtwSelectionScore& s : sel.scores)
    if (s.held_out == 90 && s.radius != 0.25) {
      radii.insert(s.radius);
      EXPECT_EQ(s.resample_length, chosen.resample_length);
      EXPECT_EQ(s.normalisation, chosen.normalisation);
      if (s.accuracy == best) {
        EXPECT_LE(chosen.radius, s.radius) << sel.str();
      }
    }
  EXPECT_EQ(radii, (std::set<double>{0.1, 0.15})) << sel.str();
  EXPECT_NE(sel.str().find("radius="), std::string::npos) << sel.str();

  core::DtwClassifier dtw(o);
  dtw.train(data);
  ASSERT_FALSE(dtw.selection().empty());
  EXPECT_EQ(dtw.options().radius, dtw.selection().scores[dtw.selection().chosen].radius);
  // Radius given: not chosen.
  core::DtwOptions fixed = o;
  fixed.choose_radius = false;
  fixed.radius = 0.3;
  const core::DtwSelection kept = core::selectDtwPreprocessing(data, {}, fixed, so);
  for (const core::DtwSelectionScore& s : kept.scores) EXPECT_EQ(s.radius, 0.3);
}
