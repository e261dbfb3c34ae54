// The session simulator (live source and bag writer): spans, frame order, sequence, transitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sign_hand/preprocess/static_gate.h"
#include "sign_hand/sim/posture_library.h"
#include "sign_hand/sim/session_simulator.h"
#include "test_human_hand.h"
#include "test_recorded_session.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;
using sign_hand::test::recordSession;
using Recorded = sign_hand::test::RecordedSession;

namespace {

const HandModel& model() { return sign_hand::test::humanHand(); }

}  // namespace

TEST(SimSession, SignsTheSequenceWithTransitionsBetweenHolds) {
  SessionConfig c;
  c.sequence = {"5", "1", "A", "0"};
  c.start_stamp_s = 1.0e9;
  c.first_frame_id = 5000;
  SessionSimulator sim(model(), c);
  ASSERT_GT(sim.plannedFrames(), 0);
  const Recorded r = recordSession(sim, 100000);
  ASSERT_TRUE(sim.finished());
  EXPECT_EQ(static_cast<std::int64_t>(r.frames.size()), sim.plannedFrames());

  std::vector<std::string> held;
  for (const auto& s : r.spans) {
    if (s.kind == GroundTruthSpan::Kind::kStatic) {
      held.push_back(s.label);
      const double seconds = (s.last_frame_id - s.first_frame_id + 1) / 120.0;
      EXPECT_GE(seconds, c.hold_min_s - 0.01);
      EXPECT_LE(seconds, c.hold_max_s + 0.01);
    } else {
      EXPECT_EQ(s.kind, GroundTruthSpan::Kind::kTransition);
      EXPECT_EQ(s.label, "");
    }
  }
  EXPECT_EQ(held, c.sequence);
  // Spans alternate transition / hold, start and end with a transition, and tile the frames.
  ASSERT_EQ(r.spans.size(), 2 * c.sequence.size() + 1);
  EXPECT_EQ(r.spans.front().first_frame_id, 5000);
  EXPECT_EQ(r.spans.back().last_frame_id, r.frames.back().frame_id);
  for (std::size_t i = 1; i < r.spans.size(); ++i)
    EXPECT_EQ(r.spans[i].first_frame_id, r.spans[i - 1].last_frame_id + 1);
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const GroundTruthSpan& s = r.spans[r.span_of[i]];
    EXPECT_GE(r.frames[i].frame_id, s.first_frame_id);
    EXPECT_LE(r.frames[i].frame_id, s.last_frame_id);
    if (i > 0) {
      EXPECT_EQ(r.frames[i].frame_id, r.frames[i - 1].frame_id + 1);
      EXPECT_NEAR(r.frames[i].stamp - r.frames[i - 1].stamp, 1.0 / 120.0, 1e-6);
    }
  }
  for (const auto& s : r.spans)
    EXPECT_NEAR(s.first_stamp_s, 1.0e9 + (s.first_frame_id - 5000) / 120.0, 1e-5);
  // The hand enters and leaves the view: invalid frames at both ends.
  EXPECT_FALSE(r.frames.front().valid);
  EXPECT_FALSE(r.frames.back().valid);
}

TEST(SimSession, TransitionsMoveHoldsStayStill) {
  SessionConfig c;
  c.sequence = {"5", "A", "5", "A"};
  c.tracking.enabled = false;
  SessionSimulator sim(model(), c);
  const Recorded r = recordSession(sim, 100000);
  const StaticGate gate;
  int hold_frames = 0, hold_still = 0, move_frames = 0, move_fast = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const HandFrame& f = r.frames[i];
    const GroundTruthSpan& s = r.spans[r.span_of[i]];
    if (!f.valid) continue;
    const bool first_of_span = f.frame_id == s.first_frame_id;
    if (s.kind == GroundTruthSpan::Kind::kStatic && !first_of_span) {
      ++hold_frames;
      // Velocity filter settling right after a transition is allowed a few frames.
      hold_still += gate.isStill(f) || f.frame_id < s.first_frame_id + 30;
    } else if (s.kind == GroundTruthSpan::Kind::kTransition) {
      ++move_frames;
      move_fast += StaticGate::maxSpeed(f) > 0.05;
    }
  }
  ASSERT_GT(hold_frames, 0);
  ASSERT_GT(move_frames, 0);
  // Entering and leaving the view is the signer's doing, not a tracking fault.
  EXPECT_FALSE(r.frames.front().valid);
  EXPECT_FALSE(r.frames.back().valid);
  EXPECT_EQ(hold_still, hold_frames);
  EXPECT_GT(static_cast<double>(move_fast) / move_frames, 0.5);
}

TEST(SimSession, SameSeedSameSessionAndAnUnseenSubject) {
  SessionConfig c;
  c.sequence = {"2", "6"};
  SessionSimulator a(model(), c), b(model(), c);
  EXPECT_EQ(a.subject().id, "s10");
  for (int i = 0; i < 600; ++i) {
    const HandFrame fa = a.next(), fb = b.next();
    ASSERT_EQ(fa.valid, fb.valid);
    ASSERT_EQ(fa.fingers[4].tip_position, fb.fingers[4].tip_position);
  }
}

TEST(SimSession, RandomSequenceNeverEndsNorRepeatsAPostureBackToBack) {
  SessionConfig c;
  c.mode = Mode::kRri;
  c.seed = 3;
  SessionSimulator sim(model(), c);
  EXPECT_EQ(sim.plannedFrames(), -1);
  EXPECT_TRUE(sim.subject().robot);
  const Recorded r = recordSession(sim, 120 * 60);
  EXPECT_FALSE(sim.finished());
  std::vector<std::string> held;
  for (const auto& s : r.spans)
    if (s.kind == GroundTruthSpan::Kind::kStatic) held.push_back(s.label);
  EXPECT_GT(held.size(), 15u);
  for (std::size_t i = 1; i < held.size(); ++i) EXPECT_NE(held[i], held[i - 1]);
  for (const auto& l : held) EXPECT_TRUE(hasPosture(Mode::kRri, l)) << l;
}

TEST(SimSession, BadConfigurationIsRefused) {
  SessionConfig unknown;
  unknown.sequence = {"5", "B"};
  unknown.mode = Mode::kRri;  // B is an HRI-only letter
  EXPECT_THROW(SessionSimulator(model(), unknown), std::invalid_argument);
  SessionConfig durations;
  durations.hold_min_s = 2.0;
  durations.hold_max_s = 1.0;
  EXPECT_THROW(SessionSimulator(model(), durations), std::invalid_argument);
}
