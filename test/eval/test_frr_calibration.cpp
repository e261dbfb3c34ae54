// The self-calibrating rejection (issue 10, eval/frr_calibration.h): on people the model has
// not seen, the thesis' fixed threshold rejects most; the calibrated one meets its target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/eval/eval_data.h"
#include "sign_hand/eval/eval_model.h"
#include "sign_hand/eval/frr_calibration.h"
#include "sign_hand/sim/synthetic_gestures.h"
#include "test_model_text.h"
#include "test_util.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;

namespace {

// Three overlapping classes in 2-D, each subject's samples shifted a little (a signer's
// style): the SVM's probabilities are mostly well below the thesis' 0.8.
EvalData overlapping(int first_subject, int subjects, int per_class, unsigned seed) {
  PostureDataset d;
  d.feature_name = "blobs";
  d.dimension = 2;
  d.class_names = {"a", "b", "c"};
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.55), shift(0.0, 0.1);
  const double centre[3][2] = {{0, 0}, {1, 0}, {0.5, 0.87}};
  for (int s = first_subject; s < first_subject + subjects; ++s) {
    const std::string who = "s" + std::to_string(s);
    const double dx = shift(rng), dy = shift(rng);
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < per_class; ++i) {
        const double x[2] = {centre[c][0] + dx + noise(rng), centre[c][1] + dy + noise(rng)};
        d.add(x, c, who);
      }
  }
  return EvalData::fromPostures(d);
}

double rejectedFraction(EvalModel& m, const EvalData& test) {
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < test.size(); ++i)
    if (m.predict(test, i).rejected) ++rejected;
  return static_cast<double>(rejected) / static_cast<double>(test.size());
}

// Four synthetic gesture classes, each sample's subject one of four (held-out subjects exist).
struct GestureTrain {
  GestureDataset samples;
  std::vector<std::string> subjects;
  EvalData eval;
};

GestureTrain gestureTrain() {
  sign_hand::sim::SyntheticGestureOptions o;
  o.classes = 4;
  o.samples_per_class = 12;
  o.dims = 3;
  o.noise = 0.2;
  GestureTrain t;
  t.samples = sign_hand::sim::makeSyntheticGestures(o);
  for (std::size_t i = 0; i < t.samples.size(); ++i)
    t.subjects.push_back("s" + std::to_string(i % 4));
  t.eval = EvalData::fromGestures(t.samples, t.subjects);
  return t;
}

// The file's text without the calibration keys of [rejection] (a file written before issue
// 10 stored them), resealed: the edit changed the body its CRC covers.
std::string withoutCalibrationKeys(const std::string& path) {
  std::istringstream in(sign_hand::test::readAll(path));
  std::string old, line;
  while (std::getline(in, line))
    if (line.rfind("method", 0) != 0 && line.rfind("target_frr", 0) != 0 &&
        line.rfind("heldout_frr", 0) != 0 && line.rfind("validation", 0) != 0)
      old += line + "\n";
  return sign_hand::test::resealedModel(old);
}

// What a loaded model says of its calibration is what `c` chose, aiming at `target`.
void expectLoadedCalibration(const RejectionCalibration& loaded, const FrrCalibration& c,
                             double target) {
  EXPECT_TRUE(loaded.calibrated());
  EXPECT_DOUBLE_EQ(loaded.target_frr, target);
  EXPECT_DOUBLE_EQ(loaded.heldout_frr, c.heldout_frr);
  EXPECT_EQ(loaded.validation, c.validation);
}

}  // namespace

TEST(FrrCalibration, ThesisThresholdRejectsMostCalibratedMeetsItsRateOnNewSubjects) {
  const EvalData train = overlapping(0, 6, 60, 1);
  const EvalData test = overlapping(10, 3, 200, 2);  // subjects never trained on

  std::unique_ptr<EvalModel> thesis = makeEvalModel("svm", {{"rejection", "thesis"}});
  thesis->train(train);
  EXPECT_EQ(thesis->calibration(), nullptr);
  const double thesis_frr = rejectedFraction(*thesis, test);
  EXPECT_GT(thesis_frr, 0.5) << "the fixed 0.8 should reject most of these";

  std::unique_ptr<EvalModel> calibrated = makeEvalModel("svm");  // the default
  calibrated->train(train);
  ASSERT_NE(calibrated->calibration(), nullptr);
  const FrrCalibration& c = *calibrated->calibration();
  EXPECT_EQ(c.key, "reject");
  EXPECT_DOUBLE_EQ(c.target_frr, 0.02);
  EXPECT_NE(c.validation.find("leave-subjects-out 5 folds of 6 subjects"), std::string::npos)
      << c.validation;
  EXPECT_EQ(c.samples, train.size());  // every training sample predicted once, held out
  // At most the target on the pool (less where a held-out subject's class would lose more
  // than 10 % to the pool's value).
  EXPECT_LE(c.heldout_frr, 0.02);
  EXPECT_NE(c.validation.find("at most 10 % of any held-out subject's class"), std::string::npos)
      << c.validation;
  EXPECT_LT(c.value, 0.8);
  const double frr = rejectedFraction(*calibrated, test);
  EXPECT_LE(frr, 0.04) << "calibrated threshold " << c.value;
  // A stated target is met the same way, and a looser target rejects more.
  std::unique_ptr<EvalModel> ten = makeEvalModel("svm", {{"target_frr", "0.1"}});
  ten->train(train);
  ASSERT_NE(ten->calibration(), nullptr);
  EXPECT_GT(ten->calibration()->value, c.value);
  const double ten_frr = rejectedFraction(*ten, test);
  EXPECT_LE(ten_frr, 0.1 + 0.04);
  EXPECT_GT(ten_frr, frr);
  // A threshold given is used as it is.
  std::unique_ptr<EvalModel> fixed = makeEvalModel("svm", {{"reject", "0.5"}});
  fixed->train(train);
  EXPECT_EQ(fixed->calibration(), nullptr);
}

TEST(FrrCalibration, EveryPostureClassifierCalibratesThroughTheSameCode) {
  const EvalData train = overlapping(0, 4, 40, 3);
  for (const char* name : {"knn", "anbc"}) {
    std::unique_ptr<EvalModel> m = makeEvalModel(name);
    m->train(train);
    ASSERT_NE(m->calibration(), nullptr) << name;
    EXPECT_EQ(m->calibration()->key, "reject") << name;
    EXPECT_LE(m->calibration()->heldout_frr, 0.02 + 1e-12) << name;
  }
  // One subject: stratified folds over the samples.
  const EvalData one = overlapping(0, 1, 60, 4);
  const FrrCalibration c = calibrateToTargetFrr("svm", {}, one, 0.05);
  EXPECT_NE(c.validation.find("stratified 5-fold"), std::string::npos) << c.validation;
  EXPECT_LE(c.heldout_frr, 0.05 + 1e-12);
}

TEST(FrrCalibration, ChoosesTheStrictestValueWithinTheBudget) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Confidence thresholds: 10 samples, 20 % may be rejected: the value is the third lowest.
  EXPECT_DOUBLE_EQ(
      chooseTargetFrrValue({0.9, 0.3, 0.5, 0.95, 0.7, 0.8, 0.6, 0.99, 0.4, 0.85}, true, 0.2), 0.5);
  // A sample no value accepts spends the budget first.
  EXPECT_DOUBLE_EQ(
      chooseTargetFrrValue({nan, 0.3, 0.5, 0.95, 0.7, 0.8, 0.6, 0.99, 0.4, 0.85}, true, 0.2), 0.4);
  EXPECT_DOUBLE_EQ(chooseTargetFrrValue({nan, nan, nan, 0.5}, true, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(chooseTargetFrrValue({0.5, 0.6}, true, 1.0), 1.0);
  // DTW's gamma (lower rejects more): accepted at gamma >= accept_at; 10 % of 10 rejected.
  EXPECT_DOUBLE_EQ(chooseTargetFrrValue({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, false, 0.1), 8.0);
  EXPECT_DOUBLE_EQ(chooseTargetFrrValue({-1, -2}, false, 0.0), 0.0);
  EXPECT_THROW(chooseTargetFrrValue({}, true, 0.1), std::invalid_argument);
}

TEST(FrrCalibration, TheCalibratedThresholdRoundTripsThroughTheModelFile) {
  const EvalData train = overlapping(0, 3, 40, 5);
  const FrrCalibration c = calibrateToTargetFrr("svm", {}, train, 0.02);
  std::unique_ptr<PostureClassifier> svm =
      makePostureClassifier("svm", {{"reject", std::to_string(c.value)}});
  svm->setRejectionCalibration(c.record());
  svm->train(train.postures);
  const std::string path = ::testing::TempDir() + "/sign_hand_frr_calibrated.model";
  svm->save(path);
  const std::unique_ptr<PostureClassifier> back = loadPostureClassifier(path);
  EXPECT_DOUBLE_EQ(back->rejectionThreshold(), svm->rejectionThreshold());
  expectLoadedCalibration(back->rejectionCalibration(), c, 0.02);

  // A model file written before the calibration existed (no method/target keys) still loads,
  // as a fixed threshold.
  const std::string old = withoutCalibrationKeys(path);
  const std::string old_path = ::testing::TempDir() + "/sign_hand_frr_old.model";
  std::ofstream(old_path) << old;
  const std::unique_ptr<PostureClassifier> legacy = loadPostureClassifier(old_path);
  EXPECT_FALSE(legacy->rejectionCalibration().calibrated());
  EXPECT_DOUBLE_EQ(legacy->rejectionThreshold(), svm->rejectionThreshold());
  // An unknown method is refused, naming the line.
  std::string bad = old;
  bad.replace(bad.find("threshold "), 0, "method guessed\n");
  const std::string bad_path = ::testing::TempDir() + "/sign_hand_frr_bad.model";
  std::ofstream(bad_path) << sign_hand::test::resealedModel(bad);
  try {
    loadPostureClassifier(bad_path);
    ADD_FAILURE() << "an unknown method loaded";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("method 'guessed'"), std::string::npos) << e.what();
  }
}

TEST(FrrCalibration, TheRegistryListsTheKeysWithDefaults) {
  for (const ClassifierSpec& s : classifierRegistry()) {
    ASSERT_NE(s.key("rejection"), nullptr) << s.name;
    ASSERT_NE(s.key("target_frr"), nullptr) << s.name;
    EXPECT_EQ(formatParamValue(s.key("rejection")->default_value), "calibrated") << s.name;
    EXPECT_THROW(s.value({{"rejection", "fixed"}}, "rejection"), std::invalid_argument);
    EXPECT_THROW(s.value({{"target_frr", "0.9"}}, "target_frr"), std::invalid_argument);
  }
  EXPECT_TRUE(rejectionPolicy("svm", {}).calibrated);
  EXPECT_FALSE(rejectionPolicy("svm", {{"rejection", "thesis"}}).calibrated);
  EXPECT_FALSE(rejectionPolicy("svm", {{"reject", "0.3"}}).calibrated);
  EXPECT_EQ(rejectionPolicy("dtw", {}).key, "gamma");
  EXPECT_EQ(rejectionPolicy("hmm", {}).key, "threshold");
  EXPECT_NE(describeClassifierKeys("knn").find("target_frr=0.02"), std::string::npos);
}

TEST(FrrCalibration, GestureClassifiersCalibrateTheirKnob) {
  const EvalData train = gestureTrain().eval;
  std::unique_ptr<EvalModel> dtw = makeEvalModel("dtw", {{"target_frr", "0.1"}});
  dtw->train(train);
  ASSERT_NE(dtw->calibration(), nullptr);
  EXPECT_EQ(dtw->calibration()->key, "gamma");
  EXPECT_LE(dtw->calibration()->heldout_frr, 0.1 + 1e-12);
  EXPECT_GE(dtw->calibration()->value, 0.0);
  EXPECT_NE(dtw->calibration()->validation.find("leave-subjects-out 4 folds"), std::string::npos);
  std::unique_ptr<EvalModel> hmm = makeEvalModel("hmm", {{"target_frr", "0.1"}});
  hmm->train(train);
  ASSERT_NE(hmm->calibration(), nullptr);
  EXPECT_EQ(hmm->calibration()->key, "threshold");
  EXPECT_LE(hmm->calibration()->heldout_frr, 0.1 + 1e-12);
}

// DTW and HMM model files keep the calibration target in [rejection] as the posture models
// do (method, target_frr, heldout_frr, validation); files without those keys still load, as
// a fixed knob.
TEST(FrrCalibration, GestureModelFilesStoreTheCalibrationTarget) {
  const GestureTrain t = gestureTrain();
  const GestureDataset& g = t.samples;
  const std::vector<std::string>& subjects = t.subjects;
  const EvalData& train = t.eval;

  // DTW: gamma calibrated to 10 % on held-out subjects.
  const FrrCalibration dc = calibrateToTargetFrr("dtw", {}, train, 0.1);
  DtwOptions dopt;
  dopt.rejection_gamma = dc.value;
  DtwClassifier dtw(dopt);
  dtw.setRejectionCalibration(dc.record());
  dtw.train(g, subjects);
  const std::string dpath = ::testing::TempDir() + "/sign_hand_frr_dtw.model";
  dtw.save(dpath);
  EXPECT_NE(sign_hand::test::readAll(dpath).find("\ntarget_frr 0.1\n"), std::string::npos);
  const DtwClassifier dback = DtwClassifier::load(dpath);
  expectLoadedCalibration(dback.rejectionCalibration(), dc, 0.1);
  EXPECT_DOUBLE_EQ(dback.options().rejection_gamma, dc.value);
  const std::string dold = ::testing::TempDir() + "/sign_hand_frr_dtw_old.model";
  std::ofstream(dold) << withoutCalibrationKeys(dpath);
  const DtwClassifier dlegacy = DtwClassifier::load(dold);
  EXPECT_FALSE(dlegacy.rejectionCalibration().calibrated());
  EXPECT_DOUBLE_EQ(dlegacy.options().rejection_gamma, dc.value);
  for (int c = 0; c < dtw.classCount(); ++c)
    EXPECT_DOUBLE_EQ(dlegacy.classThreshold(c), dtw.classThreshold(c));

  // HMM: the posterior threshold.
  const FrrCalibration hc = calibrateToTargetFrr("hmm", {}, train, 0.1);
  DhmmOptions hopt;
  hopt.rejection_threshold = hc.value;
  DhmmClassifier hmm(hopt);
  hmm.setRejectionCalibration(hc.record());
  hmm.train(g);
  const std::string hpath = ::testing::TempDir() + "/sign_hand_frr_hmm.model";
  hmm.save(hpath);
  const DhmmClassifier hback = DhmmClassifier::load(hpath);
  expectLoadedCalibration(hback.rejectionCalibration(), hc, 0.1);
  EXPECT_DOUBLE_EQ(hback.options().rejection_threshold, hc.value);
  const std::string hold = ::testing::TempDir() + "/sign_hand_frr_hmm_old.model";
  std::ofstream(hold) << withoutCalibrationKeys(hpath);
  const DhmmClassifier hlegacy = DhmmClassifier::load(hold);
  EXPECT_FALSE(hlegacy.rejectionCalibration().calibrated());
  EXPECT_DOUBLE_EQ(hlegacy.options().rejection_threshold, hc.value);

  // A model whose knob was not calibrated says so.
  DtwClassifier fixed;
  fixed.train(g, subjects);
  fixed.save(dpath);
  EXPECT_NE(sign_hand::test::readAll(dpath).find("\nmethod fixed\n"), std::string::npos);
  EXPECT_FALSE(DtwClassifier::load(dpath).rejectionCalibration().calibrated());
}

// One held-out signer's own version of one posture sits near another class: the pooled
// held-out FRR would be met by rejecting most of it (their other postures and the other
// signers are confident); the calibration keeps that signer's posture within the group bound.
TEST(FrrCalibration, KeepsEverySubjectsEveryClassWithinTheGroupBoundNotOnlyThePool) {
  PostureDataset d;
  d.feature_name = "blobs";
  d.dimension = 2;
  d.class_names = {"a", "b", "c"};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.12);
  const double centre[3][2] = {{0, 0}, {2, 0}, {1, 1.7}};
  for (int s = 0; s < 6; ++s)
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 80; ++i) {
        // s5's "c" lies a quarter of the way toward "a": right, but less certain.
        const double t = (s == 5 && c == 2) ? 0.25 : 0.0;
        const double x[2] = {(1 - t) * centre[c][0] + t * centre[0][0] + noise(rng),
                             (1 - t) * centre[c][1] + t * centre[0][1] + noise(rng)};
        d.add(x, c, "s" + std::to_string(s));
      }
  const EvalData train = EvalData::fromPostures(d);
  const FrrCalibration c = calibrateToTargetFrr("svm", {}, train, 0.02);
  // The pool alone (a group bound of 1) and the pool's target in every group (the bound at
  // the target) bracket the default.
  const FrrCalibration pool = calibrateToTargetFrr("svm", {}, train, 0.02, 5, 1, 1.0);
  const FrrCalibration strict = calibrateToTargetFrr("svm", {}, train, 0.02, 5, 1, 0.02);
  EXPECT_LT(c.value, pool.value);
  EXPECT_LE(strict.value, c.value);

  // s5 held out, the rest trained, the knob at its accepting end: s5's "c" confidences.
  std::vector<std::size_t> rest, odd;
  for (std::size_t i = 0; i < train.size(); ++i) {
    if (train.subjects[i] != "s5")
      rest.push_back(i);
    else if (train.labels()[i] == 2)
      odd.push_back(i);
  }
  std::unique_ptr<EvalModel> m = makeEvalModel("svm", {{"rejection", "thesis"}, {"reject", "0"}});
  m->train(train.subset(rest));
  std::size_t below = 0, below_pool = 0, right = 0;
  for (std::size_t i : odd) {
    const EvalOutcome o = m->predict(train, i);
    if (o.label != 2) continue;  // wrong, not rejected: not the FRR's
    ++right;
    below += o.accept_at < c.value;
    below_pool += o.accept_at < pool.value;
  }
  ASSERT_GE(right, odd.size() * 9 / 10);  // right, only less certain
  // The folds group subjects (6 in 5 folds), so s5's fold model may lack one more signer:
  // a little slack over the 10 % bound.
  EXPECT_LE(static_cast<double>(below) / right, 0.12) << "threshold " << c.value;
  // With the pool's 2 % alone the threshold lay inside s5's "c": s5's 80 samples are 5.6 % of
  // the 1440 held out, and the rest are more confident.
  EXPECT_GT(static_cast<double>(below_pool) / right, 0.25) << "pooled threshold " << pool.value;
}

// The rule on hand-made values: the pool's 2 % value, relaxed only for a group that would
// lose more than the bound to it; a quarter of the groups' own 2 % (two or three of their
// least certain samples) no longer sets it.
TEST(FrrCalibration, TheGroupBoundRelaxesThePoolOnlyWhereAGroupNeedsIt) {
  // Nine confident groups of 20 (0.90..0.995) and one of 20 less certain (0.60..0.79).
  std::vector<std::vector<double>> groups;
  for (int g = 0; g < 9; ++g) {
    groups.emplace_back();
    for (int i = 0; i < 20; ++i) groups.back().push_back(0.90 + 0.005 * i);
  }
  std::vector<double> odd;
  for (int i = 0; i < 20; ++i) odd.push_back(0.60 + 0.01 * i);
  groups.push_back(odd);
  // The pool of 200 may lose 4: the value is the fifth lowest, 0.64, which costs the odd
  // group 4 of its 20 (20 %).
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(groups, true, 0.02, 1.0), odd[4]);
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(groups, true, 0.02, 0.25), odd[4]);
  // Within 10 %: the odd group may lose 2 of its 20, so the value relaxes to its third lowest.
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(groups, true, 0.02, 0.1), odd[2]);
  // The pool's target in every group: 0 of 20 may go, the odd group's lowest.
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(groups, true, 0.02, 0.02), odd[0]);
  // Without the odd group the pool's value stands: no confident group needs relaxing.
  groups.pop_back();
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(groups, true, 0.02, 0.1), groups[0][0]);
  // DTW's gamma (lower rejects more): the mirror image, relaxed upward.
  std::vector<std::vector<double>> gammas = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9},
                                             {5, 6, 7, 8, 9, 10, 11, 12, 13, 14}};
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(gammas, false, 0.1, 1.0), 12.0);
  EXPECT_DOUBLE_EQ(chooseEveryGroupValue(gammas, false, 0.1, 0.1), 13.0);
  EXPECT_THROW(chooseEveryGroupValue({}, true, 0.02, 0.1), std::invalid_argument);
}
