// Faults in the frame stream (issue 15): a frame stamped in the future, the clock stepping
// 30 s back, ids that restart, a looping replay; finite but absurd values. Recognition must
// recover (never drop frames forever) and nothing impossible may reach a classifier.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/posture_classifier.h"
#include "sign_hand/pipeline/static_posture_recogniser.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/session_simulator.h"

using namespace sign_hand::core;
namespace sim = sign_hand::sim;

namespace {

const std::string kSource = SIGN_HAND_SOURCE_DIR;
const std::vector<std::string> kDigits{"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};

HandFrame frameAt(std::int64_t id, double stamp) {
  HandFrame f;
  f.frame_id = id;
  f.stamp = stamp;
  return f;
}

const sim::HandModel& humanHand() {
  static const sim::HandModel model = sim::HandModel::load(kSource + "/urdf/human_hand.urdf");
  return model;
}

std::vector<HandFrame> digitSession(sim::Mode mode, std::uint64_t seed, int subject) {
  sim::SessionConfig c;
  c.mode = mode;
  c.seed = seed;
  c.subject_index = subject;
  c.sequence = kDigits;
  sim::SessionSimulator sim(humanHand(), c);
  std::vector<HandFrame> frames;
  while (!sim.finished()) frames.push_back(sim.next());
  return frames;
}

// Feeds frames through a fresh HRI digits recogniser; returns the postures, and in *resumed_after
// (if given) the stream time from the fault frame to the next posture event.
std::vector<std::string> recognise(const std::vector<HandFrame>& frames,
                                   StaticRecogniserCounters* counters, std::size_t fault_index = 0,
                                   double* resumed_after = nullptr) {
  StaticPostureRecogniser rec(loadPostureClassifier(kSource + "/config/models/hri_digits.model"),
                              StaticRecogniserOptions{});
  std::vector<std::string> out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    auto p = rec.process(frames[i]);
    if (!p || p->rejected) continue;
    out.push_back(p->label);
    if (resumed_after && i > fault_index && *resumed_after < 0.0)
      *resumed_after = frames[i].stamp - frames[fault_index + 1].stamp;
  }
  if (counters) *counters = rec.counters();
  return out;
}

std::size_t matches(const std::vector<std::string>& got, const std::vector<std::string>& want) {
  // Longest common subsequence: the postures recognised in order.
  std::vector<std::vector<std::size_t>> l(got.size() + 1,
                                          std::vector<std::size_t>(want.size() + 1, 0));
  for (std::size_t i = 1; i <= got.size(); ++i)
    for (std::size_t j = 1; j <= want.size(); ++j)
      l[i][j] =
          got[i - 1] == want[j - 1] ? l[i - 1][j - 1] + 1 : std::max(l[i - 1][j], l[i][j - 1]);
  return l[got.size()][want.size()];
}

// Index of the first valid still frame after `from` (inside a held posture).
std::size_t middleOfAHold(const std::vector<HandFrame>& frames, std::size_t from) {
  for (std::size_t i = from; i < frames.size(); ++i)
    if (frames[i].valid && frames[i].palm_velocity.norm() < 0.005) return i;
  return from;
}

}  // namespace

// ---- StreamOrder ---------------------------------------------------------------------------

TEST(StreamOrder, AFrameStampedInTheFutureCostsTwoDiscontinuitiesAndNoDrops) {
  StreamOrder order;
  for (int i = 0; i < 100; ++i)
    ASSERT_EQ(order.check(frameAt(i, i / 120.0)), StreamVerdict::kInOrder);
  EXPECT_EQ(order.check(frameAt(100, 3600.0)), StreamVerdict::kDiscontinuity);  // an hour ahead
  EXPECT_EQ(order.check(frameAt(101, 101 / 120.0)), StreamVerdict::kDiscontinuity);
  for (int i = 102; i < 200; ++i)
    EXPECT_EQ(order.check(frameAt(i, i / 120.0)), StreamVerdict::kInOrder) << i;
  EXPECT_EQ(order.discontinuities(), 2u);
}

TEST(StreamOrder, ClockSteppingBackOrForwardIsOneDiscontinuity) {
  for (double step : {-30.0, +30.0}) {
    StreamOrder order;
    for (int i = 0; i < 100; ++i) order.check(frameAt(i, 1000.0 + i / 120.0));
    EXPECT_EQ(order.check(frameAt(100, 1000.0 + step + 100 / 120.0)),
              StreamVerdict::kDiscontinuity);
    for (int i = 101; i < 200; ++i)
      EXPECT_EQ(order.check(frameAt(i, 1000.0 + step + i / 120.0)), StreamVerdict::kInOrder)
          << step << " " << i;
    EXPECT_EQ(order.discontinuities(), 1u);
  }
}

TEST(StreamOrder, RestartedIdsAndALoopingReplayStartANewStream) {
  StreamOrder order;
  for (int i = 0; i < 600; ++i) order.check(frameAt(i, i / 120.0));
  // A replay that loops: the same ids and stamps again.
  EXPECT_EQ(order.check(frameAt(0, 0.0)), StreamVerdict::kDiscontinuity);
  for (int i = 1; i < 600; ++i)
    EXPECT_EQ(order.check(frameAt(i, i / 120.0)), StreamVerdict::kInOrder);
  // The device replugged: ids restart at 0 while the clock goes on.
  EXPECT_EQ(order.check(frameAt(0, 600 / 120.0)), StreamVerdict::kDiscontinuity);
  EXPECT_EQ(order.check(frameAt(1, 601 / 120.0)), StreamVerdict::kInOrder);
  EXPECT_EQ(order.discontinuities(), 2u);
}

TEST(StreamOrder, LateFramesAreDroppedButNeverForever) {
  StreamOrderOptions o;
  o.max_dropped_run = 30;
  StreamOrder order(o);
  for (int i = 0; i < 40; ++i) order.check(frameAt(i, i / 120.0));
  EXPECT_EQ(order.check(frameAt(38, 38 / 120.0)), StreamVerdict::kOutOfOrder);  // late
  EXPECT_EQ(order.check(frameAt(39, 39 / 120.0)), StreamVerdict::kOutOfOrder);  // repeated
  EXPECT_EQ(order.check(frameAt(40, 40 / 120.0)), StreamVerdict::kInOrder);
  // Ids restarting only a little lower, with stamps that agree: dropped at first, then taken
  // as a new stream after max_dropped_run frames.
  int dropped = 0;
  StreamVerdict v = StreamVerdict::kOutOfOrder;
  for (int i = 0; i < 100 && v == StreamVerdict::kOutOfOrder; ++i) {
    v = order.check(frameAt(i, (40 + i) / 120.0));  // ids from 0 again, the clock going on
    if (v == StreamVerdict::kOutOfOrder) ++dropped;
  }
  EXPECT_EQ(v, StreamVerdict::kDiscontinuity);
  EXPECT_EQ(dropped, 30);
}

// ---- the static chain on a simulated HRI digits session, with the faults injected ----------

TEST(StreamFaults, RecognitionResumesAfterAFutureStampAndAThirtySecondClockStep) {
  const std::vector<HandFrame> clean = digitSession(sim::Mode::kHri, 11, 13);
  StaticRecogniserCounters c;
  const std::vector<std::string> reference = recognise(clean, &c);
  ASSERT_GE(matches(reference, kDigits), 9u);

  // One frame stamped an hour ahead, in the middle of the third posture's hold.
  {
    std::vector<HandFrame> frames = clean;
    const std::size_t k = middleOfAHold(frames, frames.size() / 4);
    frames[k].stamp += 3600.0;
    double resumed = -1.0;
    const std::vector<std::string> got = recognise(frames, &c, k, &resumed);
    EXPECT_GE(matches(got, kDigits), 9u) << ::testing::PrintToString(got);
    EXPECT_EQ(c.discontinuities, 2u);
    EXPECT_EQ(c.defects.count(FrameDefect::kTimeBackwards), 0u);
    EXPECT_GE(resumed, 0.0);
    EXPECT_LE(resumed, 0.5);  // stream time: the next posture event within 0.5 s of the fault
  }
  // The clock steps 30 s back (NTP) mid-session: every later frame is stamped 30 s earlier.
  {
    std::vector<HandFrame> frames = clean;
    const std::size_t k = middleOfAHold(frames, frames.size() / 2);
    for (std::size_t i = k; i < frames.size(); ++i) frames[i].stamp -= 30.0;
    double resumed = -1.0;
    const std::vector<std::string> got = recognise(frames, &c, k - 1, &resumed);
    EXPECT_GE(matches(got, kDigits), 9u) << ::testing::PrintToString(got);
    EXPECT_EQ(c.discontinuities, 1u);
    EXPECT_EQ(c.defects.count(FrameDefect::kTimeBackwards), 0u);
    EXPECT_GE(resumed, 0.0);
    EXPECT_LE(resumed, 0.5);
  }
}

// classifier_node (gestures on) and score_sessions judge each frame once, with one StreamOrder,
// and hand the verdict to both paths: the recogniser decides as with its own judge.
TEST(StreamFaults, AVerdictFromOneStreamOrderForBothPathsDecidesAsTheRecognisersOwn) {
  std::vector<HandFrame> frames = digitSession(sim::Mode::kHri, 11, 13);
  const std::size_t k = middleOfAHold(frames, frames.size() / 2);
  for (std::size_t i = k; i < frames.size(); ++i) frames[i].stamp -= 30.0;  // the clock steps
  frames[middleOfAHold(frames, frames.size() / 4)].stamp += 3600.0;         // a future stamp
  StaticRecogniserCounters own;
  const std::vector<std::string> reference = recognise(frames, &own);
  StaticPostureRecogniser rec(loadPostureClassifier(kSource + "/config/models/hri_digits.model"),
                              StaticRecogniserOptions{});
  StreamOrder order(StaticRecogniserOptions{}.order);
  std::vector<std::string> got;
  for (const HandFrame& f : frames)
    if (auto p = rec.process(f, order.check(f)); p && !p->rejected) got.push_back(p->label);
  EXPECT_EQ(got, reference);
  EXPECT_EQ(rec.counters().discontinuities, own.discontinuities);
  EXPECT_EQ(rec.counters().discontinuities, 3u);
  EXPECT_EQ(order.discontinuities(), 3u);
}

// ---- plausibility --------------------------------------------------------------------------

TEST(Plausibility, AbsurdButFiniteValuesAreInvalidByReason) {
  const HandFrame good = digitSession(sim::Mode::kHri, 5, 13)[200];
  ASSERT_EQ(validateFrame(good), FrameDefect::kNone);
  std::string field;
  HandFrame f = good;
  f.palm_position.x() = 1e30;
  EXPECT_EQ(validateFrame(f, {}, &field), FrameDefect::kOutOfRange);
  EXPECT_EQ(field, "palm_position");
  f = good;
  f.fingers[2].tip_position.y() = 3e38;
  EXPECT_EQ(validateFrame(f, {}, &field), FrameDefect::kOutOfRange);
  EXPECT_EQ(field, "middle.tip_position");
  f = good;
  f.fingers[1].joints[kTip] += Vec3(0.0, 0.4, 0.0);  // a 40 cm fingertip bone
  f.fingers[1].tip_position = f.fingers[1].joints[kTip];
  EXPECT_EQ(validateFrame(f, {}, &field), FrameDefect::kImplausibleHand);
  EXPECT_EQ(field, "index.bone3");
  f = good;
  f.fingers[4].joints[kMcp] = f.fingers[1].joints[kMcp];  // no palm at all
  f.fingers[4].joints[kCarpal] = f.fingers[4].joints[kMcp];
  EXPECT_EQ(validateFrame(f, {}, &field), FrameDefect::kImplausibleHand);
  EXPECT_EQ(field, "palm_width");
  f = good;
  f.palm_velocity = Vec3(0, 0, 50.0);
  EXPECT_EQ(validateFrame(f, {}, &field), FrameDefect::kTooFast);
  f = good;
  f.palm_normal *= 1e30;
  EXPECT_EQ(validateFrame(f, {}, &field), FrameDefect::kOutOfRange);
  EXPECT_EQ(field, "palm_normal");
}

TEST(Plausibility, AbsurdFramesNeverReachTheClassifier) {
  std::vector<HandFrame> frames = digitSession(sim::Mode::kHri, 7, 13);
  for (HandFrame& f : frames) {
    f.palm_position *= 1e30;
    for (Finger& fi : f.fingers) {
      fi.tip_position *= 1e30;
      for (Vec3& j : fi.joints) j *= 1e30;
    }
  }
  StaticRecogniserCounters c;
  EXPECT_TRUE(recognise(frames, &c).empty());
  EXPECT_EQ(c.classified, 0u);
  EXPECT_GT(c.defects.count(FrameDefect::kOutOfRange), 0u);
}

TEST(Plausibility, SimulatedPeopleAndRobotAPassTheDefaultLimits) {
  // The people the bundled models and bags are made from (HRI), and robot A (RRI): no frame
  // of theirs may be refused as implausible.
  for (sim::Mode mode : {sim::Mode::kHri, sim::Mode::kRri})
    for (int subject : {0, 5, 9, 13, 17}) {
      DefectCounter d;
      double max_speed = 0.0;
      for (const HandFrame& f : digitSession(mode, 100 + subject, subject)) {
        d.add(validateFrame(f));
        max_speed = std::max(max_speed, f.palm_velocity.norm());
      }
      EXPECT_EQ(d.count(FrameDefect::kOutOfRange), 0u) << d.summary();
      EXPECT_EQ(d.count(FrameDefect::kImplausibleHand), 0u) << d.summary();
      EXPECT_EQ(d.count(FrameDefect::kTooFast), 0u) << d.summary();
      EXPECT_LT(max_speed, ValidationOptions{}.max_speed);
    }
}
