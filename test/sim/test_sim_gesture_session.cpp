// Mixed sessions: postures, dynamic gestures, pauses and meaningless movement in one stream,
// with ground-truth spans that tile it.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/session_simulator.h"
#include "test_human_hand.h"
#include "test_recorded_session.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;
using sign_hand::test::recordSession;
using Recorded = sign_hand::test::RecordedSession;
using Kind = GroundTruthSpan::Kind;

namespace {

const HandModel& model() { return sign_hand::test::humanHand(); }

}  // namespace

TEST(SimGestureSession, RandomMixedSpansTileEveryFrameAndHoldAllKinds) {
  SessionConfig c;
  c.seed = 31;
  c.gestures = gestureNames();
  SessionSimulator sim(model(), c);
  const Recorded r = recordSession(sim, 120 * 120);
  ASSERT_FALSE(r.spans.empty());
  // Every frame lies in the span announced last, and spans follow each other without gaps.
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const GroundTruthSpan& s = r.spans[r.span_of[i]];
    EXPECT_GE(r.frames[i].frame_id, s.first_frame_id);
    EXPECT_LE(r.frames[i].frame_id, s.last_frame_id);
  }
  for (std::size_t k = 1; k < r.spans.size(); ++k)
    EXPECT_EQ(r.spans[k].first_frame_id, r.spans[k - 1].last_frame_id + 1);
  std::set<Kind> kinds;
  std::set<std::string> gestures;
  for (const auto& s : r.spans) {
    kinds.insert(s.kind);
    if (s.kind == Kind::kDynamic) {
      EXPECT_TRUE(isGesture(s.label)) << s.label;
      gestures.insert(s.label);
      const double seconds = (s.last_frame_id - s.first_frame_id + 1) / c.tracking.fps;
      EXPECT_GE(seconds, 4.0 - 1e-9);
      EXPECT_LE(seconds, 6.0 + 1e-9);
    }
    if (s.kind == Kind::kStatic) {
      EXPECT_TRUE(hasPosture(c.mode, s.label)) << s.label;
    }
    if (s.kind == Kind::kTransition) {
      EXPECT_EQ(s.label, "");
    }
  }
  EXPECT_EQ(kinds, (std::set<Kind>{Kind::kStatic, Kind::kDynamic, Kind::kTransition}));
  EXPECT_GE(gestures.size(), 5u);
}

TEST(SimGestureSession, FiniteMixedSequenceInOrderWithValidGestureFrames) {
  SessionConfig c;
  c.seed = 5;
  c.gestures = gestureNames();
  c.sequence = {"grab", "5", "love"};
  c.tracking.enabled = false;
  SessionSimulator sim(model(), c);
  const Recorded r = recordSession(sim, 100000);
  ASSERT_TRUE(sim.finished());
  EXPECT_EQ(static_cast<std::int64_t>(r.frames.size()), sim.plannedFrames());
  std::vector<std::pair<Kind, std::string>> order;
  for (const auto& s : r.spans) order.emplace_back(s.kind, s.label);
  const std::vector<std::pair<Kind, std::string>> expected = {
      {Kind::kTransition, ""}, {Kind::kDynamic, "grab"}, {Kind::kTransition, ""},
      {Kind::kStatic, "5"},    {Kind::kTransition, ""},  {Kind::kDynamic, "love"},
      {Kind::kTransition, ""}};
  EXPECT_EQ(order, expected);
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    if (r.spans[r.span_of[i]].kind == Kind::kDynamic) {
      EXPECT_EQ(validateFrame(r.frames[i]), FrameDefect::kNone) << i;
    }
}

TEST(SimGestureSession, UnknownGestureOrBadSharesAreRefused) {
  SessionConfig c;
  c.gestures = {"wave"};
  EXPECT_THROW(SessionSimulator(model(), c), std::invalid_argument);
  c.gestures = {"grab"};
  c.gesture_share = 0.9;
  c.idle_share = 0.2;
  EXPECT_THROW(SessionSimulator(model(), c), std::invalid_argument);
  // Without gestures a gesture name is not a posture.
  SessionConfig postures_only;
  postures_only.sequence = {"grab"};
  EXPECT_THROW(SessionSimulator(model(), postures_only), std::invalid_argument);
}
