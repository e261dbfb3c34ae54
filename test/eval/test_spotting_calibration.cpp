// The gesture model's rejection calibrated on spotted windows (eval/spotting_calibration.h):
// the per-class choice on hand-made values, the evidence a session gives (independent of any
// threshold), and the leave-subjects-out calibration end to end on simulated signers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/eval/spotting_calibration.h"
#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/gesture_recording.h"
#include "sign_hand/sim/session_simulator.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;
using namespace sign_hand::sim;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const HandModel& hand() {
  static const HandModel m =
      HandModel::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  return m;
}

PreparedGestures recordings(int subjects) {
  GestureRecordingConfig rc;
  rc.subjects = subjects;
  return prepareGestures(groupGestureRecordings(generateGestureRecordings(hand(), rc)),
                         gestureNames());
}

SpottingSession session(const std::vector<std::string>& sequence, int subject, std::uint64_t seed) {
  SessionConfig c;
  c.seed = seed;
  c.subject_index = subject;
  c.gestures = gestureNames();
  c.sequence = sequence;
  SessionSimulator sim(hand(), c);
  SpottingSession s;
  s.subject = sim.subject().id;
  while (!sim.finished()) {
    s.frames.push_back(sim.next());
    if (sim.spanStarted() && sim.span().kind == GroundTruthSpan::Kind::kDynamic)
      s.gestures.push_back({sim.span().first_frame_id, sim.span().last_frame_id, sim.span().label});
  }
  return s;
}

DtwOptions allSamples() {
  DtwOptions o;
  o.templates = DtwTemplateSelection::kAllSamples;
  return o;
}

}  // namespace

TEST(SpottingGamma, NoFalseEventsAcceptsEveryGesture) {
  // Own 0.1, 0.5, 1.0: every one accepted from 1.0 on; without a pad, 1.0.
  SpottingGammaOptions none;
  none.pad_share = 0.0;
  EXPECT_DOUBLE_EQ(chooseSpottingGamma({0.5, 0.1, 1.0}, {3.0}, none), 1.0);
  // The default pad, a quarter of the 10th-90th percentile gap (0.18 .. 0.9) ...
  const SpottingGammaOptions pad;
  EXPECT_NEAR(chooseSpottingGamma({0.5, 0.1, 1.0}, {}, pad), 1.0 + 0.25 * (0.9 - 0.18), 1e-12);
  // ... stops half-way to a false event just above.
  EXPECT_NEAR(chooseSpottingGamma({0.5, 0.1, 1.0}, {1.05, 7.0}, pad), 1.025, 1e-12);
}

TEST(SpottingGamma, ConflictsMinimiseMissedPlusFalse) {
  // own 0 1 2 3, foreign 1.5 2.5: errors 3 at 0, 2 at 1, 3 at 1.5, 2 at 2, 3 at 2.5, 2 at 3.
  // The lowest minimiser (1) wins, padded by at most half the gap to 1.5.
  SpottingGammaOptions none;
  none.pad_share = 0.0;
  EXPECT_NEAR(chooseSpottingGamma({3.0, 0.0, 2.0, 1.0}, {2.5, 1.5}), 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(chooseSpottingGamma({3.0, 0.0, 2.0, 1.0}, {2.5, 1.5}, none), 1.0);
  const SpottingGammaOptions pad;
  // A gesture no window of its class reached (+inf) is missed at every gamma; a false event
  // below every gesture is accepted only if that saves more gestures than it costs.
  EXPECT_NEAR(chooseSpottingGamma({kInf, 0.2, 0.4}, {0.3}, pad), 0.2 + 0.25 * (0.38 - 0.22), 1e-12);
  EXPECT_GE(chooseSpottingGamma({0.2, 0.4, 0.45}, {0.3}), 0.45);
}

TEST(SpottingGamma, NeverBelowTheFloor) {
  SpottingGammaOptions o;
  o.min_gamma = 0.5;
  EXPECT_GE(chooseSpottingGamma({-2.0, -1.0}, {0.1}, o), 0.5);
  EXPECT_GE(chooseSpottingGamma({}, {}, o), 0.5);
}

TEST(SpottingEvidence, OneValuePerGestureAndTheSameAtAnyThreshold) {
  const PreparedGestures train = recordings(10);
  auto strict = std::make_shared<DtwClassifier>(allSamples());
  strict->train(train.data);
  auto lenient = std::make_shared<DtwClassifier>(*strict);
  strict->setRejectionGamma(-5.0);  // rejects everything
  lenient->setRejectionGamma(5.0);
  const SpottingSession s = session({"3", "one", "idle", "no", "7", "grab", "2"}, 12, 71);
  ASSERT_EQ(s.gestures.size(), 3u);
  const GestureSpotterOptions spot;
  const SpottingEvidence a = collectSpottingEvidence(strict, spot, s);
  const SpottingEvidence b = collectSpottingEvidence(lenient, spot, s);
  ASSERT_EQ(a.own.size(), strict->classNames().size());
  std::size_t own = 0;
  for (std::size_t c = 0; c < a.own.size(); ++c) {
    own += a.own[c].size();
    EXPECT_EQ(a.own[c], b.own[c]) << c;
    EXPECT_EQ(a.foreign[c], b.foreign[c]) << c;
  }
  EXPECT_EQ(own, 3u);
  // An unseen signer's gestures are found by windows of their own class, near the training
  // distances (a few deviations at most).
  for (const std::string g : {"one", "no", "grab"}) {
    const auto& names = strict->classNames();
    const std::size_t c = std::find(names.begin(), names.end(), g) - names.begin();
    ASSERT_EQ(a.own[c].size(), 1u) << g;
    EXPECT_LT(a.own[c][0], 3.0) << g;
  }
  // The accumulation appends class by class.
  SpottingEvidence sum = a;
  sum.add(b);
  EXPECT_EQ(sum.own[0].size(), 2 * a.own[0].size());
}

TEST(SpottingCalibration, LeavesEachSubjectOutAndGivesEveryClassAGamma) {
  const PreparedGestures train = recordings(6);
  std::vector<std::string> asked;
  const std::vector<std::string> gestures = gestureNames();
  auto sessions = [&](const std::string& who) {
    asked.push_back(who);
    std::vector<std::string> seq = {"3"};
    seq.insert(seq.end(), gestures.begin(), gestures.end());
    seq.push_back("5");
    const int index = std::stoi(who.substr(1));
    return std::vector<SpottingSession>{session(seq, index, 1)};
  };
  SpottingGammaOptions o;
  o.folds = 3;
  const SpottingGammaCalibration c =
      calibrateSpottingGamma(allSamples(), train.data, train.subjects, {}, sessions, o);
  EXPECT_EQ(asked, (std::vector<std::string>{"s00", "s03", "s01", "s04", "s02", "s05"}));
  ASSERT_EQ(c.gamma.size(), gestures.size());
  for (std::size_t k = 0; k < gestures.size(); ++k) {
    EXPECT_TRUE(std::isfinite(c.gamma[k])) << gestures[k];
    EXPECT_EQ(c.own[k], 6) << gestures[k];  // one per held-out signer
    EXPECT_LE(c.missed[k], c.own[k]);
    EXPECT_LE(c.falses[k], c.foreign[k]);
  }
  EXPECT_NE(c.validation.find("3 folds of 6 subjects, 6 sessions"), std::string::npos)
      << c.validation;
  const RejectionCalibration r = c.record();
  EXPECT_TRUE(r.calibrated());
  EXPECT_GE(r.heldout_frr, 0.0);
  EXPECT_LE(r.heldout_frr, 1.0);
  EXPECT_NE(c.summary().find("grab"), std::string::npos);
  // The model takes the gammas and keeps them in its file (test_dtw_classifier.cpp).
  DtwClassifier m(allSamples());
  m.train(train.data);
  m.setClassRejectionGammas(c.gamma);
  EXPECT_EQ(m.classRejectionGamma(3), c.gamma[3]);

  // One subject cannot be held out.
  std::vector<std::string> one(train.subjects.size(), "s00");
  EXPECT_THROW(calibrateSpottingGamma(allSamples(), train.data, one, {}, sessions, o),
               std::invalid_argument);
}
