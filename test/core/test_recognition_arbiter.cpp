// The static/dynamic arbitration (postprocess/recognition_arbiter.h), by hand-worked timelines.
#include <gtest/gtest.h>

#include "sign_hand/pipeline/recognition_arbiter.h"

using namespace sign_hand::core;

namespace {

RecognisedPosture posture(const std::string& label, double stamp, std::int64_t id) {
  RecognisedPosture p;
  p.label = label;
  p.stamp = stamp;
  p.frame_id = id;
  p.confidence = 0.99;
  return p;
}

SpottedGesture gesture(const std::string& label, double first, double last) {
  SpottedGesture g;
  g.label = label;
  g.first_stamp = first;
  g.last_stamp = last;
  return g;
}

std::vector<std::string> labels(const std::vector<RecognisedPosture>& ps) {
  std::vector<std::string> out;
  for (const auto& p : ps) out.push_back(p.label);
  return out;
}

}  // namespace

TEST(RecognitionArbiter, APostureWaitsForTheHoldoffThenPasses) {
  ArbiterOptions o;
  o.static_holdoff_s = 3.0;
  RecognitionArbiter a(o);
  a.addPosture(posture("3", 10.0, 1200));
  EXPECT_TRUE(a.release(12.9, std::nullopt).empty());
  const auto out = a.release(13.0, std::nullopt);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, "3");
  EXPECT_EQ(out[0].frame_id, 1200);  // the frame that recognised it, not the release time
  EXPECT_EQ(a.counters().postures_released, 1u);
  EXPECT_EQ(a.waiting(), 0u);
}

TEST(RecognitionArbiter, AGestureSupersedesThePosturesInsideIt) {
  RecognitionArbiter a(ArbiterOptions{3.0, 0.3});
  a.addPosture(posture("5", 9.0, 1));    // before the gesture (slack 0.3 s): goes out first
  a.addPosture(posture("1", 11.5, 2));   // the handshape "one" passes through: dropped
  a.addPosture(posture("5", 14.1, 3));   // within the slack after its end: dropped
  a.addPosture(posture("7", 15.0, 4));   // after it: waits on
  EXPECT_EQ(labels(a.addGesture(gesture("one", 10.0, 14.0))), (std::vector<std::string>{"5"}));
  EXPECT_EQ(a.counters().postures_superseded, 2u);
  EXPECT_EQ(labels(a.release(20.0, std::nullopt)), (std::vector<std::string>{"7"}));
}

TEST(RecognitionArbiter, MovementStillBeingMatchedKeepsThePosturesInsideItWaiting) {
  RecognitionArbiter a(ArbiterOptions{3.0, 0.3});
  a.addPosture(posture("9", 12.0, 1));
  // The spotter is matching windows that start at 11.0 s: "9" may be a gesture's handshape.
  EXPECT_TRUE(a.release(16.0, std::nullopt, 11.0).empty());
  // Its windows now start after the posture (plus slack): the posture was not in a gesture.
  EXPECT_TRUE(a.release(16.1, std::nullopt, 12.2).empty());
  EXPECT_EQ(labels(a.release(16.2, std::nullopt, 12.4)), (std::vector<std::string>{"9"}));
}

TEST(RecognitionArbiter, APendingGestureCandidateKeepsPosturesInsideItWaiting) {
  RecognitionArbiter a(ArbiterOptions{1.0, 0.0});
  a.addPosture(posture("1", 11.0, 1));
  a.addPosture(posture("2", 16.0, 2));
  const SpottedGesture pending = gesture("one", 10.0, 13.0);
  // At 17.5 both postures are past the hold-off, but "1" lies inside the candidate: it and,
  // to keep the order, "2" wait.
  EXPECT_TRUE(a.release(17.5, pending).empty());
  // The candidate was not confirmed (it vanished): both go, in order.
  EXPECT_EQ(labels(a.release(17.6, std::nullopt)), (std::vector<std::string>{"1", "2"}));
}

TEST(RecognitionArbiter, ZeroHoldoffPassesAtOnceAndFlushReleasesTheRest) {
  RecognitionArbiter a(ArbiterOptions{0.0, 0.3});
  a.addPosture(posture("7", 5.0, 1));
  EXPECT_EQ(labels(a.release(5.0, std::nullopt)), (std::vector<std::string>{"7"}));
  RecognitionArbiter b(ArbiterOptions{3.0, 0.3});
  b.addPosture(posture("8", 5.0, 1));
  EXPECT_EQ(labels(b.flush()), (std::vector<std::string>{"8"}));
  EXPECT_THROW(RecognitionArbiter(ArbiterOptions{-1.0, 0.3}), std::invalid_argument);
}
