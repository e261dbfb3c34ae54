// The live static chain (validate -> gate -> average -> feature -> SVM -> debounce) on a
// simulated session, with the shipped HRI digits model: postures come out once each, in
// order, and broken frames slipped into the stream are dropped and counted by reason without
// disturbing the recognition.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/session_simulator.h"

using namespace sign_hand::core;
namespace sim = sign_hand::sim;

namespace {

const std::string kSource = SIGN_HAND_SOURCE_DIR;

std::unique_ptr<StaticPostureRecogniser> makeRecogniser() {
  return std::make_unique<StaticPostureRecogniser>(
      loadPostureClassifier(kSource + "/config/models/hri_digits.model"),
      StaticRecogniserOptions{});
}

sim::SessionConfig session(std::vector<std::string> sequence, std::uint64_t seed) {
  sim::SessionConfig c;
  c.mode = sim::Mode::kHri;
  c.seed = seed;
  c.subject_index = 13;  // unseen by the model (trained on s00-s09)
  c.sequence = std::move(sequence);
  return c;
}

}  // namespace

TEST(StaticRecogniser, SignedDigitsComeOutOnceEachInOrder) {
  const sim::HandModel model = sim::HandModel::load(kSource + "/urdf/human_hand.urdf");
  sim::SessionSimulator sim(model, session({"1", "5", "7", "2"}, 3));
  auto rec = makeRecogniser();
  std::vector<std::string> out;
  while (!sim.finished())
    if (auto p = rec->process(sim.next()); p && !p->rejected) out.push_back(p->label);
  EXPECT_EQ(out, (std::vector<std::string>{"1", "5", "7", "2"}));
  EXPECT_GT(rec->counters().classified, 100u);
  EXPECT_GT(rec->counters().moving, 0u);  // the transitions were gated out
}

TEST(StaticRecogniser, BrokenFramesAreCountedByReasonAndDoNotDisturbRecognition) {
  const sim::HandModel model = sim::HandModel::load(kSource + "/urdf/human_hand.urdf");
  sim::SessionSimulator sim(model, session({"3", "8"}, 4));
  auto rec = makeRecogniser();
  std::vector<std::string> out;
  int n = 0;
  HandFrame last_good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (!sim.finished()) {
    HandFrame f = sim.next();
    if (auto p = rec->process(f); p && !p->rejected) out.push_back(p->label);
    if (f.valid) last_good = f;
    if (++n % 97 != 0 || !last_good.valid) continue;
    // After every 97th frame, one broken frame of each kind. Validation runs before the order
    // check, so the first three count as their own defect although they repeat the last id.
    HandFrame bad = last_good;
    bad.palm_position.x() = nan;
    rec->process(bad);
    bad = last_good;
    bad.palm_normal.setZero();
    rec->process(bad);
    bad = last_good;
    for (auto& j : bad.fingers[3].joints) j.setZero();
    bad.fingers[3].tip_position.setZero();
    rec->process(bad);
    bad = last_good;
    bad.frame_id -= 50;  // older than what was already seen
    bad.stamp -= 1.0;
    rec->process(bad);
  }
  EXPECT_EQ(out, (std::vector<std::string>{"3", "8"}));
  const DefectCounter& d = rec->counters().defects;
  EXPECT_GT(d.count(FrameDefect::kNonFinite), 0u);
  EXPECT_GT(d.count(FrameDefect::kZeroVector), 0u);
  EXPECT_GT(d.count(FrameDefect::kMissingFinger), 0u);
  EXPECT_GT(d.count(FrameDefect::kTimeBackwards), 0u);
  EXPECT_GT(d.count(FrameDefect::kNotValid), 0u);  // the simulator's own dropouts
  EXPECT_EQ(d.count(FrameDefect::kNonFinite), d.count(FrameDefect::kZeroVector));
}

TEST(StaticRecogniser, RefusesAClassifierWhoseFeatureItCannotCompute) {
  EXPECT_THROW(StaticPostureRecogniser(nullptr, StaticRecogniserOptions{}), std::invalid_argument);
}
