#include <gtest/gtest.h>

#include "sign_hand/pipeline/posture_debouncer.h"

using namespace sign_hand::core;

namespace {

constexpr double kDt = 1.0 / 120.0;

DebouncerOptions opts() {
  DebouncerOptions o;
  o.window_frames = 10;
  o.min_fraction = 0.8;
  o.rearm_after_s = 0.3;
  return o;
}

// Feeds n answers of one label; returns how many events came out and the last one.
int feed(PostureDebouncer& d, int label, int n, double& t, PostureEvent* last = nullptr) {
  int events = 0;
  for (int i = 0; i < n; ++i, t += kDt) {
    if (auto ev = d.addAnswer(label, 0.9)) {
      ++events;
      if (last) *last = *ev;
    }
  }
  return events;
}

}  // namespace

TEST(PostureDebouncer, HeldPostureYieldsOneEventAfterTheWindowFills) {
  PostureDebouncer d(opts());
  double t = 0;
  int events = 0;
  for (int i = 0; i < 9; ++i, t += kDt) events += d.addAnswer(3, 0.9).has_value();
  EXPECT_EQ(events, 0);  // window not yet full
  PostureEvent ev;
  EXPECT_EQ(feed(d, 3, 500, t, &ev), 1);
  EXPECT_EQ(ev.label, 3);
  EXPECT_FALSE(ev.rejected);
  EXPECT_NEAR(ev.confidence, 0.9, 1e-12);
}

TEST(PostureDebouncer, ChangeOfPostureIsReportedWithoutAGap) {
  PostureDebouncer d(opts());
  double t = 0;
  EXPECT_EQ(feed(d, 1, 50, t), 1);
  PostureEvent ev;
  EXPECT_EQ(feed(d, 2, 50, t, &ev), 1);
  EXPECT_EQ(ev.label, 2);
}

TEST(PostureDebouncer, NoisyWindowBelowFractionIsNotReported) {
  PostureDebouncer d(opts());
  double t = 0;
  int events = 0;
  for (int i = 0; i < 200; ++i, t += kDt)
    events += d.addAnswer(i % 3 == 0 ? 4 : 5, 0.9).has_value();
  EXPECT_EQ(events, 0);  // 5 holds only two thirds of any window
}

TEST(PostureDebouncer, SingleOutliersDoNotBreakAHold) {
  PostureDebouncer d(opts());
  double t = 0;
  int events = 0;
  for (int i = 0; i < 200; ++i, t += kDt)
    events += d.addAnswer(i % 10 == 0 ? 8 : 7, 0.9).has_value();
  EXPECT_EQ(events, 1);
}

TEST(PostureDebouncer, ShortBreakDoesNotRearmLongBreakDoes) {
  PostureDebouncer d(opts());
  double t = 0;
  EXPECT_EQ(feed(d, 6, 30, t), 1);
  for (int i = 0; i < 12; ++i, t += kDt)
    d.addGap(t, PostureDebouncer::Gap::kMotion);  // 0.1 s of clear motion
  EXPECT_EQ(feed(d, 6, 30, t), 0);
  for (int i = 0; i < 60; ++i, t += kDt)
    d.addGap(t, PostureDebouncer::Gap::kMotion);  // 0.5 s of clear motion
  EXPECT_EQ(feed(d, 6, 30, t), 1);
}

TEST(PostureDebouncer, DriftDoesNotRearmHowEverLong) {
  PostureDebouncer d(opts());
  double t = 0;
  EXPECT_EQ(feed(d, 6, 30, t), 1);
  for (int i = 0; i < 240; ++i, t += kDt)
    d.addGap(t, PostureDebouncer::Gap::kDrift);  // 2 s of drift
  EXPECT_EQ(feed(d, 6, 30, t), 0);
}

TEST(PostureDebouncer, AbsenceAloneNeedsLongerToRearm) {
  PostureDebouncer d(opts());  // rearm_after_absence_s: 0.5 (the default)
  double t = 0;
  EXPECT_EQ(feed(d, 4, 30, t), 1);
  for (int i = 0; i < 36; ++i, t += kDt)
    d.addGap(t, PostureDebouncer::Gap::kAbsence);  // 0.3 s dropout
  EXPECT_EQ(feed(d, 4, 30, t), 0);
  for (int i = 0; i < 72; ++i, t += kDt)
    d.addGap(t, PostureDebouncer::Gap::kAbsence);  // 0.6 s away
  EXPECT_EQ(feed(d, 4, 30, t), 1);
}

TEST(PostureDebouncer, BreaksMustBeContinuousToRearm) {
  PostureDebouncer d(opts());
  double t = 0;
  EXPECT_EQ(feed(d, 2, 30, t), 1);
  for (int k = 0; k < 10; ++k) {  // ten 0.1 s breaks separated by drift: never 0.3 s at once
    for (int i = 0; i < 12; ++i, t += kDt) d.addGap(t, PostureDebouncer::Gap::kMotion);
    d.addGap(t, PostureDebouncer::Gap::kDrift);
    t += kDt;
  }
  EXPECT_EQ(feed(d, 2, 30, t), 0);
}

TEST(PostureDebouncer, RejectedHoldYieldsOneRejectedEvent) {
  PostureDebouncer d(opts());
  double t = 0;
  PostureEvent ev;
  EXPECT_EQ(feed(d, -1, 100, t, &ev), 1);
  EXPECT_TRUE(ev.rejected);
  EXPECT_EQ(ev.label, -1);
}
