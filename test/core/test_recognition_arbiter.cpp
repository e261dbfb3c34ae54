// The static/dynamic arbitration by motion (pipeline/recognition_arbiter.h), on hand-made
// frame sequences at 120 frames/s: holds, transitions, gestures with a held handshape, a
// gesture right after a posture and a posture right after a gesture.
#include <gtest/gtest.h>

#include <cmath>

#include "sign_hand/pipeline/recognition_arbiter.h"
#include "sign_hand/pipeline/stream_silence.h"
#include "test_record_frames.h"

using namespace sign_hand::core;

namespace {

// Drives an arbiter frame by frame the way classifier_node does (observe, the recogniser's
// answer if any, release), recording what comes out and on which frame.
class Timeline {
 public:
  explicit Timeline(const ArbiterOptions& o = {}) : arbiter(o) {}

  // n frames of a held hand (palm at `palm`), all parts near 2 mm/s.
  void still(int n, const std::string& answer_at_18 = "") {
    for (int k = 0; k < n; ++k) {
      HandFrame f = test::stillFrame(id, 0.0);
      place(&f);
      step(f, k == 17 && !answer_at_18.empty() ? answer_at_18 : "");
    }
  }
  // n frames of a transition: the palm and the fingertips move at 0.2 m/s, the palm travels.
  void transition(int n) {
    for (int k = 0; k < n; ++k) {
      HandFrame f = test::stillFrame(id, 0.0);
      palm_ += Vec3(0.2 / 120.0, 0.0, 0.0);
      place(&f);
      f.palm_velocity = Vec3(0.2, 0.0, 0.0);
      for (auto& fi : f.fingers) fi.tip_velocity = Vec3(0.2, 0.0, 0.0);
      step(f, "");
    }
  }
  // n frames of a gesture changing its handshape in place: fingertips at 0.06 m/s, palm still.
  void reshape(int n) {
    for (int k = 0; k < n; ++k) {
      HandFrame f = test::stillFrame(id, 0.0);
      place(&f);
      for (int i = 1; i < kFingerCount; ++i) f.fingers[i].tip_velocity = Vec3(0.0, -0.06, 0.0);
      step(f, "");
    }
  }
  // A still run in which the index fingertip starts moving: 2 mm/s rising 0.25 mm/s a frame
  // (a minimum-jerk movement leaving rest), the answer at its 18th frame.
  void onset(int n, const std::string& answer_at_18) {
    for (int k = 0; k < n; ++k) {
      HandFrame f = test::stillFrame(id, 0.0);
      place(&f);
      f.fingers[1].tip_velocity = Vec3(0.0, 0.002 + 0.00025 * k, 0.0);
      step(f, k == 17 ? answer_at_18 : "");
    }
  }
  void moveTo(const Vec3& palm) { palm_ = palm; }
  // One frame as classifier_node hands it on: observed, the recogniser's answer if any, then
  // whatever the arbiter releases.
  void step(const HandFrame& f, const std::string& answer) {
    arbiter.observe(f);
    if (!answer.empty()) {
      RecognisedPosture p;
      p.label = answer;
      p.label_index = 0;
      p.confidence = 0.95;
      p.frame_id = f.frame_id;
      p.stamp = f.stamp;
      arbiter.addPosture(p);
    }
    for (const auto& p : arbiter.release(pending)) out.push_back(p);
    ++id;
  }

  RecognitionArbiter arbiter;
  std::optional<SpottedGesture> pending;
  std::vector<ArbitratedPosture> out;
  std::int64_t id = 1;

 private:
  void place(HandFrame* f) {
    const Vec3 shift = palm_ - f->palm_position;
    f->palm_position += shift;
    for (auto& fi : f->fingers) fi.tip_position += shift;
  }
  Vec3 palm_ = Vec3(0.0, 0.35, 0.0);
};

SpottedGesture gesture(const std::string& label, double first, double last) {
  SpottedGesture g;
  g.label = label;
  g.first_stamp = first;
  g.last_stamp = last;
  return g;
}

double stampOf(std::int64_t id) { return static_cast<double>(id) / 120.0; }

}  // namespace

TEST(RecognitionArbiter, AHoldCountsOnceTheHandHasBeenStillForTheHoldTime) {
  Timeline t;
  t.transition(60);
  const std::int64_t first_still = t.id;
  t.still(120, "3");
  ASSERT_EQ(t.out.size(), 1u);
  const ArbitratedPosture& p = t.out[0];
  EXPECT_EQ(p.posture.label, "3");
  EXPECT_EQ(p.hold_first_frame_id, first_still);
  // Emitted on the frame the 0.25 s hold completed (30 frames in), not later.
  EXPECT_EQ(p.posture.frame_id, first_still + 30);
  EXPECT_NEAR(p.posture.stamp - p.hold_first_stamp, 0.25, 1e-9);
  EXPECT_DOUBLE_EQ(p.hold_complete_stamp, p.posture.stamp);
  EXPECT_EQ(t.arbiter.counters().postures_released, 1u);
  EXPECT_EQ(t.arbiter.waiting(), 0u);
}

TEST(RecognitionArbiter, AHandSlowingBetweenTwoMovementsIsNeverSigned) {
  Timeline t;
  t.transition(60);
  t.still(22, "5");  // 0.18 s still: the recogniser answered, the hold did not complete
  t.transition(60);  // and the hand moved on
  t.still(10);
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
  EXPECT_EQ(t.arbiter.waiting(), 0u);
}

TEST(RecognitionArbiter, DriftOfAHeldHandDoesNotLoseThePosture) {
  Timeline t;
  t.transition(60);
  t.still(22, "7");
  // A burst of drift (30 mm/s, over the gate, under a transition's speed) for 0.2 s.
  for (int k = 0; k < 24; ++k) {
    HandFrame f = test::stillFrame(t.id, 0.0);
    f.fingers[2].tip_velocity = Vec3(0.0, 0.03, 0.0);
    t.arbiter.observe(f);
    for (const auto& p : t.arbiter.release(std::nullopt)) t.out.push_back(p);
    ++t.id;
  }
  EXPECT_TRUE(t.out.empty());
  t.still(40);  // the hold starts over and completes
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.label, "7");
}

TEST(RecognitionArbiter, AGesturesHeldHandshapeIsNotAPosture) {
  Timeline t;
  t.transition(60);
  t.still(10);        // the gesture's first handshape, briefly
  t.reshape(150);     // 5 -> 1 in place: 1.25 s of finger motion, the palm still
  t.still(100, "1");  // the held "1" of the gesture "one"
  t.reshape(150);     // 1 -> 5
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_in_gesture, 1u);
  // The spotter reports the gesture: nothing was waiting, nothing comes out before it.
  EXPECT_TRUE(t.arbiter.addGesture(gesture("one", stampOf(70), stampOf(t.id))).empty());
}

TEST(RecognitionArbiter, AMovementStartingInTheHoldKeepsItFromCompleting) {
  Timeline t;
  t.transition(60);
  t.onset(60, "5");  // the index starts to bend while still under the gate
  t.reshape(100);
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
  // The same hold with the tremor of a held hand (a burst that rises and falls) completes.
  Timeline u;
  u.transition(60);
  u.still(20, "5");
  for (int k = 0; k < 6; ++k) {
    HandFrame f = test::stillFrame(u.id, 0.0);
    f.fingers[1].tip_velocity = Vec3(0.0, k < 3 ? 0.004 + 0.002 * k : 0.008 - 0.002 * (k - 3), 0.0);
    u.arbiter.observe(f);
    for (const auto& p : u.arbiter.release(std::nullopt)) u.out.push_back(p);
    ++u.id;
  }
  u.still(40);
  ASSERT_EQ(u.out.size(), 1u);
  EXPECT_EQ(u.out[0].posture.label, "5");
}

TEST(RecognitionArbiter, AHeldPostureMovedByTheWholeHandStillCountsOnTime) {
  // The signer re-places a held posture: palm and fingertips speed up together (the shape
  // unchanged), rising past the gate before the hold completes. That is no gesture leaving its
  // handshape and no transition: the hold completes on time.
  auto run = [](bool whole_hand) {
    Timeline t;
    t.transition(60);
    const std::int64_t first_still = t.id;
    t.still(22, "8");
    for (int k = 0; k < 12; ++k) {
      HandFrame f = test::stillFrame(t.id, 0.0);
      const Vec3 v(0.0, 0.004 + 0.003 * k, 0.0);
      if (whole_hand) f.palm_velocity = v;
      for (int i = whole_hand ? 0 : 1; i < (whole_hand ? kFingerCount : 2); ++i)
        f.fingers[i].tip_velocity = v;
      t.arbiter.observe(f);
      for (const auto& p : t.arbiter.release(std::nullopt)) t.out.push_back(p);
      ++t.id;
    }
    t.transition(30);
    return std::make_pair(t.out, first_still);
  };
  const auto [moved, first_still] = run(true);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].posture.label, "8");
  EXPECT_EQ(moved[0].posture.frame_id, first_still + 30);
  // The index alone speeding up the same way is the shape changing: the hold does not complete.
  EXPECT_TRUE(run(false).first.empty());
}

TEST(RecognitionArbiter, AGestureRightAfterAPosture) {
  Timeline t;
  t.transition(60);
  t.still(60, "9");  // the posture goes out at once, not held back for the gesture
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.label, "9");
  const double gesture_start = stampOf(t.id);
  t.reshape(150);
  t.still(100, "4");  // the gesture "four" holds its handshape
  t.reshape(150);
  t.still(20, "5");  // and ends on its open hand, briefly, before the next transition
  t.transition(60);
  EXPECT_EQ(t.out.size(), 1u);
  EXPECT_TRUE(t.arbiter.addGesture(gesture("four", gesture_start, stampOf(t.id - 60))).empty());
  EXPECT_EQ(t.arbiter.counters().postures_in_gesture, 1u);
  EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
}

TEST(RecognitionArbiter, APostureRightAfterAGesture) {
  Timeline t;
  t.transition(60);
  t.reshape(150);    // the last part of a gesture
  t.transition(60);  // and the hand goes to the next posture
  const std::int64_t first_still = t.id;
  t.still(60, "2");
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.label, "2");
  EXPECT_EQ(t.out[0].posture.frame_id, first_still + 30);
  EXPECT_EQ(t.arbiter.counters().postures_in_gesture, 0u);
}

TEST(RecognitionArbiter, APendingGestureCandidateKeepsThePosturesInsideItWaiting) {
  Timeline t;
  t.transition(60);
  const double hold_start = stampOf(t.id);
  t.pending = gesture("one", hold_start - 1.0, hold_start + 2.0);
  t.still(60, "1");
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.waiting(), 1u);
  // The candidate is confirmed: the posture inside it is superseded.
  EXPECT_TRUE(t.arbiter.addGesture(*t.pending).empty());
  EXPECT_EQ(t.arbiter.counters().postures_superseded, 1u);
  t.pending.reset();
  // A candidate that vanishes lets the posture go.
  t.transition(60);
  t.pending = gesture("one", stampOf(t.id) - 1.0, stampOf(t.id) + 2.0);
  t.still(60, "3");
  EXPECT_TRUE(t.out.empty());
  t.pending.reset();
  t.still(1);
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.label, "3");
}

TEST(RecognitionArbiter, AGestureReleasesThePosturesBeforeItFirst) {
  Timeline t;
  t.transition(60);
  const double first_hold = stampOf(t.id);
  t.pending = gesture("grab", first_hold + 5.0, first_hold + 8.0);  // later: does not cover it
  t.still(60, "6");
  ASSERT_EQ(t.out.size(), 1u);  // not covered: out at once
  t.transition(60);
  t.pending = gesture("grab", stampOf(t.id) - 0.1, stampOf(t.id) + 3.0);
  t.still(60, "8");  // covered by the candidate: waits
  EXPECT_EQ(t.out.size(), 1u);
  const auto before =
      t.arbiter.addGesture(gesture("grab", stampOf(t.id) + 1.0, stampOf(t.id) + 4.0));
  ASSERT_EQ(before.size(), 1u);  // the real gesture starts later: "8" goes out ahead of it
  EXPECT_EQ(before[0].posture.label, "8");
}

TEST(RecognitionArbiter, AHandRestingOutsideTheSigningSpaceIsNoPosture) {
  Timeline t;
  t.transition(60);
  t.moveTo(Vec3(0.0, 0.45 * std::cos(0.7), 0.45 * std::sin(0.7)));  // low and far, 40 deg off
  t.still(120, "5");
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_outside_space, 1u);
}

TEST(RecognitionArbiter, TheStreamEndingReleasesCompletedHoldsOnly) {
  Timeline t;
  t.transition(60);
  t.pending = gesture("one", 0.0, 100.0);
  t.still(60, "1");
  t.pending.reset();
  RecognitionArbiter& a = t.arbiter;
  const auto out = a.flush();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].posture.label, "1");
  EXPECT_EQ(a.waiting(), 0u);
}

TEST(RecognitionArbiter, RefusesBadOptions) {
  ArbiterOptions o;
  o.hold_s = -0.1;
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
  o = ArbiterOptions{};
  o.onset_frames = 1;
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
  o = ArbiterOptions{};
  o.gesture_motion_s = 0.0;
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
}

TEST(RecognitionArbiter, AHoldEnteredByOneFingerJumpingIsNoPosture) {
  Timeline t;
  t.transition(60);
  t.still(60, "5");  // a posture, out after its hold
  ASSERT_EQ(t.out.size(), 1u);
  // A tracking glitch: the index alone jumps (its neighbour's place) and decays; the hand
  // looks still again in a shape it never made.
  for (int k = 0; k < 40; ++k) {
    HandFrame f = test::stillFrame(t.id, 0.0);
    f.fingers[1].tip_velocity = Vec3(0.0, 1.0 * std::exp(-k / 8.0) + 0.002, 0.0);
    t.arbiter.observe(f);
    for (const auto& p : t.arbiter.release(std::nullopt)) t.out.push_back(p);
    ++t.id;
  }
  t.still(60, "9");
  EXPECT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.arbiter.counters().postures_after_glitch, 1u);
  // A real transition afterwards: the next posture counts.
  t.transition(60);
  t.still(60, "2");
  ASSERT_EQ(t.out.size(), 2u);
  EXPECT_EQ(t.out[1].posture.label, "2");
}

TEST(StreamSilence, SaysOnceThatTheStreamStoppedAndRearmsWhenFramesReturn) {
  StreamSilence s(0.5);
  EXPECT_FALSE(s.becameSilent(10.0));  // no frame yet: nothing has stopped
  s.frameArrived(10.0);
  EXPECT_FALSE(s.becameSilent(10.4));
  EXPECT_TRUE(s.becameSilent(10.5));
  EXPECT_FALSE(s.becameSilent(11.0));  // once per silence
  EXPECT_FALSE(s.becameSilent(20.0));
  s.frameArrived(20.0);
  EXPECT_FALSE(s.becameSilent(20.2));
  EXPECT_TRUE(s.becameSilent(20.6));
  EXPECT_EQ(s.silences(), 2u);
  StreamSilence off(0.0);
  off.frameArrived(0.0);
  EXPECT_FALSE(off.becameSilent(100.0));
}

// The stream stops while a posture waits behind the spotter's pending candidate: on silence
// the node flushes the arbiter (classifier_node's ~silence_timeout), and the held posture
// goes out instead of waiting for frames that may never come; a hold still building up is
// dropped, not published.
TEST(RecognitionArbiter, FlushOnSilencePublishesTheCompletedHoldThatWaits) {
  Timeline t;
  StreamSilence silence(0.5);
  t.transition(60);
  t.pending = gesture("one", stampOf(t.id) - 1.0, stampOf(t.id) + 2.0);
  t.still(60, "1");  // complete, but inside the candidate: waits
  silence.frameArrived(100.0);
  EXPECT_TRUE(t.out.empty());
  ASSERT_EQ(t.arbiter.waiting(), 1u);
  EXPECT_FALSE(silence.becameSilent(100.3));
  ASSERT_TRUE(silence.becameSilent(100.6));
  const auto out = t.arbiter.flush();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].posture.label, "1");
  EXPECT_EQ(t.arbiter.waiting(), 0u);

  // The stream comes back, a posture is answered and the stream stops before its hold completes.
  t.pending.reset();
  t.transition(60);
  t.still(20, "7");  // answered at its 18th frame; 20 frames (0.17 s) is no complete hold
  silence.frameArrived(200.0);
  ASSERT_TRUE(silence.becameSilent(201.0));
  EXPECT_TRUE(t.arbiter.flush().empty());
  EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
}

namespace {

// One frame of a held hand with the given fingertip velocities changed (others as stillFrame).
void heldFrame(Timeline& t, int finger, const Vec3& v, const std::string& answer = "") {
  HandFrame f = test::stillFrame(t.id, 0.0);
  if (finger >= 0) f.fingers[static_cast<std::size_t>(finger)].tip_velocity = v;
  t.step(f, answer);
}

}  // namespace

TEST(RecognitionArbiter, AHoldRidesOutOneFingertipsTrackingBlipAndCompletesOnTime) {
  // The thumb jumps (a swap with its neighbour: 5 mm/s to 0.3 m/s in one frame) and decays
  // while the hand holds the posture: the hold's clock runs on and it completes 0.25 s after
  // its first still frame, during the blip, instead of 0.25 s after the blip.
  Timeline t;
  t.transition(60);
  const std::int64_t first_still = t.id;
  t.still(24, "0");
  for (int k = 0; k < 30; ++k) heldFrame(t, 0, Vec3(0.0, 0.3 * std::exp(-k / 6.0) + 0.002, 0.0));
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.label, "0");
  EXPECT_EQ(t.out[0].posture.frame_id, first_still + 30);
  EXPECT_EQ(t.out[0].hold_first_frame_id, first_still);
  // A blip before the recogniser's answer: the hold the answer saw starts after it (the finger
  // was misplaced until then), the clock has run since the hand came to rest: out at once.
  Timeline u;
  u.transition(60);
  u.still(12);
  for (int k = 0; k < 22; ++k)  // under the gate again at its 23rd frame
    heldFrame(u, 4, Vec3(0.3 * std::exp(-k / 6.0) + 0.002, 0.0, 0.0));
  const std::int64_t after_blip = u.id;
  u.still(30, "1");
  ASSERT_EQ(u.out.size(), 1u);
  EXPECT_EQ(u.out[0].hold_first_frame_id, after_blip);
  EXPECT_EQ(u.out[0].posture.frame_id, after_blip + 17);
  // One part speeding up slowly is no blip: a finger starting a movement breaks the hold.
  Timeline w;
  w.transition(60);
  w.still(22, "5");
  for (int k = 0; k < 40; ++k) heldFrame(w, 1, Vec3(0.0, 0.01 + 0.002 * k, 0.0));
  w.transition(30);
  EXPECT_TRUE(w.out.empty());
  EXPECT_EQ(w.arbiter.counters().postures_transitional, 1u);
}

TEST(RecognitionArbiter, AHoldRidesOutAShortDropoutAndTheWholeHandDrifting) {
  Timeline t;
  t.transition(60);
  const std::int64_t first_still = t.id;
  t.still(24, "2");
  for (int k = 0; k < 10; ++k) {  // 83 ms without a hand
    t.arbiter.observe(test::invalidFrame(t.id, 0.0));
    for (const auto& p : t.arbiter.release(std::nullopt)) t.out.push_back(p);
    ++t.id;
  }
  EXPECT_TRUE(t.out.empty());  // it cannot complete without seeing the hand
  const std::int64_t back = t.id;
  t.still(5);
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.frame_id, back);  // on the first frame the hand is seen again
  EXPECT_EQ(t.out[0].hold_first_frame_id, first_still);
  // The signer re-places the held hand for 0.3 s (palm and fingertips at 40 mm/s together, the
  // shape unchanged), longer than hold_wobble_max: the hold completes on time during it.
  Timeline u;
  u.transition(60);
  const std::int64_t rest = u.id;
  u.still(22, "8");
  for (int k = 0; k < 36; ++k) {
    HandFrame f = test::stillFrame(u.id, 0.0);
    f.palm_velocity = Vec3(0.04, 0.0, 0.0);
    for (auto& fi : f.fingers) fi.tip_velocity = Vec3(0.04, 0.002, 0.0);
    u.arbiter.observe(f);
    for (const auto& p : u.arbiter.release(std::nullopt)) u.out.push_back(p);
    ++u.id;
  }
  ASSERT_EQ(u.out.size(), 1u);
  EXPECT_EQ(u.out[0].posture.frame_id, rest + 30);
}

TEST(RecognitionArbiter, ASlowStartInsideTheHoldIsSeenWithinTheLatencyBudget) {
  // The index of "click" leaves the open hand so slowly that it stays under the gate for the
  // whole hold: 2 mm/s rising 0.13 mm/s a frame (6 mm/s only after 0.25 s). The hold waits
  // onset_trend_wait for the rise to show, and the rise goes on: no posture.
  ArbiterOptions o;
  Timeline t(o);
  t.transition(60);
  for (int k = 0; k < 60; ++k)
    heldFrame(t, 1, Vec3(0.0, 0.002 + 0.00013 * k, 0.0), k == 17 ? "5" : "");
  t.reshape(60);
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
  // A jitter burst that swings (7 Hz, up to 9 mm/s) makes the hold wait too, but it completes
  // when the wait is over: within 0.3 s of its first still frame.
  Timeline u(o);
  u.transition(60);
  const std::int64_t first_still = u.id;
  for (int k = 0; k < 60; ++k) {
    const double swing = k < 20 ? 0.0 : 0.007 * std::fabs(std::sin(M_PI * 7.0 * (k - 20) / 120.0));
    heldFrame(u, 2, Vec3(0.0, 0.002 + swing, 0.0), k == 17 ? "4" : "");
  }
  ASSERT_EQ(u.out.size(), 1u);
  EXPECT_EQ(u.out[0].posture.label, "4");
  EXPECT_GT(u.out[0].posture.frame_id, first_still + 30);
  EXPECT_LE(u.out[0].posture.frame_id, first_still + 36);
  // Without the rise, the same hold completes at posture_hold exactly.
  Timeline w(o);
  w.transition(60);
  const std::int64_t rest = w.id;
  w.still(60, "4");
  ASSERT_EQ(w.out.size(), 1u);
  EXPECT_EQ(w.out[0].posture.frame_id, rest + 30);
}

TEST(RecognitionArbiter, ANewLabelAfterABlipInTheSameHoldIsAGlitch) {
  // The index jumps to its neighbour's place and stays: the recogniser, riding the blip out,
  // answers a shape the hand never made. The hold's first posture went out; the new one is not.
  Timeline t;
  t.transition(60);
  t.still(40, "5");
  ASSERT_EQ(t.out.size(), 1u);
  for (int k = 0; k < 20; ++k) heldFrame(t, 1, Vec3(0.0, 0.4 * std::exp(-k / 4.0) + 0.002, 0.0));
  t.still(60, "9");
  EXPECT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.arbiter.counters().postures_after_glitch, 1u);
}

namespace {

// One frame: the palm `offset` from its rest place moving at `palm_v`, fingertips 1-4 at
// `palm_v + shape_v` (the shape changing when shape_v is not zero), the thumb with the palm.
void movingFrame(Timeline& t, const Vec3& offset, const Vec3& palm_v, const Vec3& shape_v,
                 const std::string& answer = "") {
  HandFrame f = test::stillFrame(t.id, 0.0);
  f.palm_position += offset;
  f.palm_velocity = palm_v;
  for (int i = 0; i < kFingerCount; ++i) {
    f.fingers[i].tip_position += offset;
    f.fingers[i].tip_velocity = palm_v + (i > 0 ? shape_v : Vec3::Zero());
  }
  t.step(f, answer);
}

void invalidFrames(Timeline& t, int n) {
  for (int k = 0; k < n; ++k) {
    t.arbiter.observe(test::invalidFrame(t.id, 0.0));
    for (const auto& p : t.arbiter.release(std::nullopt)) t.out.push_back(p);
    ++t.id;
  }
}

}  // namespace

TEST(RecognitionArbiter, AHoldThatAMovementStartingKeptWaitingDoesNotRestartAfterADropout) {
  // "click" leaving the open hand: the index speeds up inside the hold (so it waits), goes over
  // the gate, the device loses the hand for 0.17 s, and the hand comes back with the SDK's
  // at-rest velocities. The hold must not start over there and complete at once.
  Timeline t;
  t.transition(60);
  t.onset(50, "3");
  invalidFrames(t, 20);
  t.still(60);
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
  // The same dropout inside a plain hold broken by drift only: the hold starts over and counts.
  Timeline u;
  u.transition(60);
  u.still(22, "3");
  for (int k = 0; k < 24; ++k) heldFrame(u, 2, Vec3(0.0, 0.03, 0.0));
  invalidFrames(u, 10);
  u.still(60);
  ASSERT_EQ(u.out.size(), 1u);
  EXPECT_EQ(u.out[0].posture.label, "3");
}

TEST(RecognitionArbiter, AGesturesHandshapeAnsweredAgainAfterOneFingerMovesIsNoPosture) {
  Timeline t;
  t.transition(60);
  t.reshape(150);
  t.still(60, "4");  // the held "4" of "four": in the gesture
  EXPECT_EQ(t.arbiter.counters().postures_in_gesture, 1u);
  // The thumb starts back slowly (one part, under a transition's speed) and stops again: the
  // recogniser answers the same handshape again, which is still the gesture's.
  for (int k = 0; k < 40; ++k) heldFrame(t, 0, Vec3(0.0, 0.03, 0.0));
  t.still(60, "4");
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_in_gesture, 2u);
}

TEST(RecognitionArbiter, AGestureReplacedMidWayIsNoPosture) {
  // "come": the four fingers close for a second with the palm in place, then the signer shifts
  // the whole hand 30 mm while they go on closing (the palm starts to move 1 s after the shape
  // did), and the fist is held.
  Timeline t;
  t.transition(60);
  t.still(10);
  const Vec3 closing(0.0, -0.06, 0.0), shift(0.1, 0.0, 0.0);
  for (int k = 0; k < 120; ++k) movingFrame(t, Vec3::Zero(), Vec3::Zero(), closing);
  for (int k = 0; k < 36; ++k) movingFrame(t, shift * (k / 120.0), shift, closing);
  for (int k = 0; k < 60; ++k)
    movingFrame(t, Vec3(0.03, 0.0, 0.0), Vec3(0.0005, 0.0, 0.0), Vec3::Zero(), k == 17 ? "0" : "");
  EXPECT_TRUE(t.out.empty());
  EXPECT_EQ(t.arbiter.counters().postures_in_gesture, 1u);
  // After a gesture comes to rest, a transition that moves the palm as far, the shape changing
  // with it from rest, leads to a posture.
  Timeline u;
  u.transition(60);
  u.still(10);
  for (int k = 0; k < 120; ++k) movingFrame(u, Vec3::Zero(), Vec3::Zero(), closing);
  u.still(6);  // the gesture's end at rest, briefly
  for (int k = 0; k < 36; ++k) movingFrame(u, shift * (k / 120.0), shift, closing);
  const std::int64_t first_still = u.id;
  for (int k = 0; k < 60; ++k)
    movingFrame(u, Vec3(0.03, 0.0, 0.0), Vec3(0.0005, 0.0, 0.0), Vec3::Zero(), k == 17 ? "0" : "");
  ASSERT_EQ(u.out.size(), 1u);
  EXPECT_EQ(u.out[0].posture.label, "0");
  EXPECT_EQ(u.out[0].posture.frame_id, first_still + 30);
}

TEST(RecognitionArbiter, AnOpenHandThatBeginsAGestureIsDecidedWithinTheLatencyBudget) {
  // The index of "click" leaves the open hand slower still than onset and trend see within the
  // hold: 1 mm/s, rising 0.16 mm/s a frame from the 12th still frame (under 4 mm/s at 0.25 s).
  auto run = [](const std::string& label, bool rising) {
    Timeline t;
    t.transition(60);
    const std::int64_t first_still = t.id;
    for (int k = 0; k < 45; ++k) {
      const double v = 0.001 + (rising && k > 12 ? 0.00016 * (k - 12) : 0.0);
      heldFrame(t, 1, Vec3(0.0, v, 0.0), k == 17 ? label : "");
    }
    return std::make_pair(t, first_still);
  };
  {
    auto [t, first_still] = run("5", true);  // the open hand begins gestures: dropped at 0.3 s
    EXPECT_TRUE(t.out.empty());
    EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
  }
  {
    auto [t, first_still] = run("5", false);  // held still: out once the look-ahead is over
    ASSERT_EQ(t.out.size(), 1u);
    EXPECT_EQ(t.out[0].posture.frame_id, first_still + 36);
  }
  {
    auto [t, first_still] = run("3", true);  // no gesture begins with "3": out at posture_hold
    ASSERT_EQ(t.out.size(), 1u);
    EXPECT_EQ(t.out[0].posture.frame_id, first_still + 30);
  }
  ArbiterOptions o;
  o.rise_fit_r2 = 1.5;
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
  o = ArbiterOptions{};
  o.rise_fit_max_slope = 0.001;  // under rise_fit_slope
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
}

TEST(RecognitionArbiter, AGesturesHandshapeAnsweredAgainAfterTheWholeHandMovedIsNoPosture) {
  // The held "4" of "four"; the signer then re-places the whole hand (the palm at 0.1 m/s for
  // 0.3 s, 30 mm, the fingertips with it: 5 mm/s against the palm), which re-arms the recogniser,
  // and the same handshape is answered again: still the gesture's, no posture.
  auto run = [](double shape_speed) {
    Timeline t;
    t.transition(60);
    t.still(10);
    t.reshape(150);
    t.still(60, "4");
    const Vec3 shift(0.1, 0.0, 0.0);
    for (int k = 0; k < 36; ++k)
      movingFrame(t, shift * (k / 120.0), shift, Vec3(shape_speed, 0.0, 0.0));
    for (int k = 0; k < 60; ++k)
      movingFrame(t, Vec3(0.03, 0.0, 0.0), Vec3(0.0005, 0.0, 0.0), Vec3::Zero(),
                  k == 17 ? "4" : "");
    return t;
  };
  const Timeline rigid = run(0.005);
  EXPECT_TRUE(rigid.out.empty());
  EXPECT_EQ(rigid.arbiter.counters().postures_in_gesture, 2u);
  // A transition to the same handshape turns the hand: the fingertips move against the palm
  // (30 mm/s) and the handshape held after it is a posture.
  const Timeline turned = run(0.03);
  ASSERT_EQ(turned.out.size(), 1u);
  EXPECT_EQ(turned.out[0].posture.label, "4");
  EXPECT_EQ(turned.arbiter.counters().postures_in_gesture, 1u);
}

TEST(RecognitionArbiter, AFingertipSwingingBackUpAsTheTrendWaitEndsDoesNotDropTheHold) {
  // The middle fingertip swings (under the gate): up to 8 mm/s, down to 1 mm/s, and back up to
  // 9 mm/s two frames before posture_hold, where it stays. Risen, and not fallen back since its
  // lowest by the end of onset_trend_wait, but not on a line: the hold completes when the wait
  // is over, within 0.3 s.
  auto speed = [](int k) { return k < 20 ? 0.002 : k < 24 ? 0.008 : k < 28 ? 0.001 : 0.009; };
  Timeline t;
  t.transition(60);
  const std::int64_t first_still = t.id;
  for (int k = 0; k < 45; ++k) heldFrame(t, 2, Vec3(0.0, speed(k), 0.0), k == 17 ? "3" : "");
  ASSERT_EQ(t.out.size(), 1u);
  EXPECT_EQ(t.out[0].posture.label, "3");
  EXPECT_EQ(t.out[0].posture.frame_id, first_still + 36);
}

TEST(RecognitionArbiter, APostureReachedStraightFromAGesturesEndCounts) {
  // A gesture reshapes the hand in place for 1.25 s, rests under motion_break (its end), and a
  // short transition follows at once: the shape changes together with the palm, which travels
  // only 12 mm (0.03 m/s for 0.4 s). The posture held after it is no gesture's handshape.
  auto run = [](const Vec3& palm_v) {
    Timeline t;
    t.transition(60);
    const Vec3 rest(0.0005, 0.0, 0.0), closing(0.0, -0.08, 0.0);
    for (int k = 0; k < 10; ++k) movingFrame(t, Vec3::Zero(), rest, Vec3::Zero());
    for (int k = 0; k < 150; ++k) movingFrame(t, Vec3::Zero(), Vec3::Zero(), -closing);
    for (int k = 0; k < 10; ++k) movingFrame(t, Vec3::Zero(), rest, Vec3::Zero());
    for (int k = 0; k < 48; ++k) movingFrame(t, palm_v * (k / 120.0), palm_v, closing);
    for (int k = 0; k < 60; ++k)
      movingFrame(t, palm_v * 0.4, Vec3(0.0005, 0.0, 0.0), Vec3::Zero(), k == 17 ? "2" : "");
    return t;
  };
  const Timeline transition = run(Vec3(0.03, 0.0, 0.0));
  ASSERT_EQ(transition.out.size(), 1u);
  EXPECT_EQ(transition.out[0].posture.label, "2");
  // The same shape change with the palm in place goes on reshaping the hand: a gesture's.
  const Timeline in_place = run(Vec3::Zero());
  EXPECT_TRUE(in_place.out.empty());
  EXPECT_EQ(in_place.arbiter.counters().postures_in_gesture, 1u);
}

TEST(RecognitionArbiter, AFingertipMovingOneWayAgainstThePalmIsAMovementStarting) {
  // The index moves at a steady 8.5 mm/s against the palm (under the gate, its speed flat: no
  // onset, trend or rising line), one way for the whole hold (a gesture leaving the handshape)
  // or one way and then back (a held hand's finger wandering out and back). `turn`: the frame of
  // the still run at which it turns back (< 0: never).
  auto run = [](const std::string& label, int turn) {
    Timeline t;
    t.transition(60);
    const std::int64_t first_still = t.id;
    for (int k = 0; k < 60; ++k) {
      const double v = turn >= 0 && k >= turn ? -0.0085 : 0.0085;
      heldFrame(t, 1, Vec3(0.0, v, 0.0), k == 17 ? label : "");
    }
    return std::make_pair(t, first_still);
  };
  {
    // The open hand (it begins gestures) decided at 0.3 s: moving one way, it waits
    // steady_wait (0.1 s), still does, and is dropped.
    auto [t, first_still] = run("5", -1);
    EXPECT_TRUE(t.out.empty());
    EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
  }
  {
    // Turned back at 0.3 s: moving one way when first decided, not at the wait's end: out at
    // 0.4 s.
    auto [t, first_still] = run("5", 36);
    ASSERT_EQ(t.out.size(), 1u);
    EXPECT_EQ(t.out[0].posture.frame_id, first_still + 48);
  }
  {
    // Any other posture is checked as its hold completes (0.25 s), likewise; the drop observer
    // hears the reason's name from the drop-reason table.
    Timeline t;
    std::vector<std::string> reasons;
    t.arbiter.setDropObserver(
        [&reasons](const ArbitratedPosture&, const std::string& why) { reasons.push_back(why); });
    t.transition(60);
    for (int k = 0; k < 60; ++k) heldFrame(t, 1, Vec3(0.0, 0.0085, 0.0), k == 17 ? "3" : "");
    EXPECT_TRUE(t.out.empty());
    EXPECT_EQ(t.arbiter.counters().postures_transitional, 1u);
    ASSERT_EQ(reasons.size(), 1u);
    EXPECT_EQ(reasons[0], dropReasonName(DropReason::kSteadyMotion));
    EXPECT_STREQ(dropReasonName(DropReason::kSteadyMotion), "transitional: steady motion");
  }
  {
    auto [t, first_still] = run("3", 30);
    ASSERT_EQ(t.out.size(), 1u);
    EXPECT_EQ(t.out[0].posture.frame_id, first_still + 42);
  }
  {
    // Off (steady_speed 0): the steady motion is not seen, the hold completes at posture_hold.
    ArbiterOptions o;
    o.steady_speed = 0.0;
    Timeline t(o);
    t.transition(60);
    const std::int64_t first_still = t.id;
    for (int k = 0; k < 60; ++k) heldFrame(t, 1, Vec3(0.0, 0.0085, 0.0), k == 17 ? "3" : "");
    ASSERT_EQ(t.out.size(), 1u);
    EXPECT_EQ(t.out[0].posture.frame_id, first_still + 30);
  }
  ArbiterOptions o;
  o.steady_frames = 1;
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
  o = ArbiterOptions{};
  o.steady_wait_s = -0.1;
  EXPECT_THROW(RecognitionArbiter{o}, std::invalid_argument);
}
