// Continuous gesture spotting (pipeline/gesture_spotter.h) on simulated full-rate streams: a
// model trained the thesis' way (30 frames at 0.2 s, signers s00-s09) must find each gesture of
// an unseen signer's mixed session once, in order, wherever it starts, and report nothing for
// held postures, pauses and meaningless movement; bad input is counted, never fatal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/dynamic/dtw_classifier.h"
#include "sign_hand/eval/gesture_spotting_score.h"
#include "sign_hand/pipeline/gesture_spotter.h"
#include "sign_hand/sim/gesture_library.h"
#include "sign_hand/sim/gesture_recording.h"
#include "sign_hand/sim/session_simulator.h"

using namespace sign_hand::core;
using namespace sign_hand::eval;
using namespace sign_hand::sim;

namespace {

const HandModel& hand() {
  static const HandModel m =
      HandModel::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  return m;
}

// As scripts/train_models.sh: every training sample a template, gamma for live spotting.
std::shared_ptr<const DtwClassifier> model() {
  static const std::shared_ptr<const DtwClassifier> m = [] {
    GestureRecordingConfig rc;
    rc.subjects = 10;
    const auto rows = generateGestureRecordings(hand(), rc);
    const PreparedGestures prepared = prepareGestures(groupGestureRecordings(rows), gestureNames());
    DtwOptions o;
    o.templates = DtwTemplateSelection::kAllSamples;
    o.rejection_gamma = 1.5;
    auto c = std::make_shared<DtwClassifier>(o);
    c->train(prepared.data);
    return c;
  }();
  return m;
}

struct SpotRun {
  std::vector<FrameSpan> truth, reports;
  std::vector<HandFrame> frames;
};

SpotRun spot(const std::vector<std::string>& sequence, int subject, std::uint64_t seed,
             GestureSpotter* spotter,
             std::size_t max_frames = std::numeric_limits<std::size_t>::max()) {
  SessionConfig c;
  c.seed = seed;
  c.subject_index = subject;
  c.gestures = gestureNames();
  c.sequence = sequence;
  SessionSimulator sim(hand(), c);
  SpotRun r;
  while (!sim.finished() && r.frames.size() < max_frames) {
    r.frames.push_back(sim.next());
    if (sim.spanStarted() && sim.span().kind == GroundTruthSpan::Kind::kDynamic)
      r.truth.push_back({sim.span().first_frame_id, sim.span().last_frame_id, sim.span().label});
    if (auto g = spotter->process(r.frames.back()))
      r.reports.push_back({g->first_frame_id, g->last_frame_id, g->label});
  }
  return r;
}

}  // namespace

TEST(GestureSpotter, FindsEachGestureOnceInOrderWhereverItStarts) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  // Postures, pauses and fidgeting between the gestures: the gestures start at arbitrary
  // frames, not on any block boundary.
  const SpotRun r =
      spot({"3", "grab", "idle", "no", "5", "one", "idle", "love", "2"}, 15, 41, &spotter);
  if (auto g = spotter.flush()) FAIL() << "nothing should still wait at the end, got " << g->label;
  const SpottingScore s = scoreSpotting(r.truth, r.reports);
  EXPECT_EQ(s.spans, 4);
  EXPECT_EQ(s.correct, 4) << "reported " << s.recognised.size();
  EXPECT_EQ(s.false_alarms, 0);
  EXPECT_EQ(s.duplicates, 0);
  EXPECT_EQ(s.recognised, (std::vector<std::string>{"grab", "no", "one", "love"}));
  EXPECT_EQ(spotter.counters().gestures, 4u);
  EXPECT_GT(spotter.counters().windows_still, 0u);  // the held postures never reach the DTW
}

TEST(GestureSpotter, ReportsNothingForPosturesPausesAndMeaninglessMovement) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  const SpotRun r = spot({"1", "idle", "4", "idle", "idle", "7", "idle", "0"}, 16, 42, &spotter);
  EXPECT_TRUE(r.reports.empty()) << r.reports.size()
                                 << " false alarms, first: " << r.reports.front().label;
  EXPECT_FALSE(spotter.flush().has_value());
  EXPECT_GT(spotter.counters().windows_classified, 0u);  // the movement was looked at, and rejected
  EXPECT_EQ(spotter.counters().windows_rejected, spotter.counters().windows_classified);
}

TEST(GestureSpotter, AGestureCutOffByTheEndOfTheStreamIsNotReported) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  // "no" takes 4-6 s; stop 2 s into it (lead-in ~0.8 s + transition <= 0.8 s + 2 s).
  const SpotRun r = spot({"no", "3"}, 17, 43, &spotter, static_cast<std::size_t>(3.2 * 120));
  EXPECT_TRUE(r.reports.empty());
  EXPECT_FALSE(spotter.flush().has_value());
}

TEST(GestureSpotter, UnusableFramesAreCountedPerReasonAndTheStreamGoesOn) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  SessionConfig c;
  c.seed = 44;
  c.subject_index = 12;
  c.gestures = gestureNames();
  c.sequence = {"grab", "2"};
  SessionSimulator sim(hand(), c);
  std::vector<std::string> labels;
  int k = 0;
  while (!sim.finished()) {
    HandFrame f = sim.next();
    ++k;
    if (k % 97 == 0)
      f.palm_normal.x() = std::numeric_limits<double>::quiet_NaN();  // a corrupt frame
    if (k % 89 == 0)
      f.fingers[2].tip_position.setZero(), f.fingers[2].joints.fill(Vec3::Zero());  // a lost finger
    if (auto g = spotter.process(f)) labels.push_back(g->label);
  }
  if (auto g = spotter.flush()) labels.push_back(g->label);
  EXPECT_EQ(labels, (std::vector<std::string>{"grab"}));
  EXPECT_GT(spotter.counters().defects.count(FrameDefect::kNonFinite), 0u);
  EXPECT_GT(spotter.counters().defects.total(),
            spotter.counters().defects.count(FrameDefect::kNonFinite));
}

TEST(GestureSpotter, TimeGoingBackwardsRestartsTheHistory) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  SessionConfig c;
  c.seed = 45;
  c.subject_index = 13;
  c.gestures = gestureNames();
  c.sequence = {"4", "come", "6"};
  SessionSimulator sim(hand(), c);
  std::vector<HandFrame> frames;
  while (!sim.finished()) frames.push_back(sim.next());
  std::vector<std::string> labels;
  // The recording twice, as a looping replay sends it: the second pass restarts the stream.
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& f : frames)
      if (auto g = spotter.process(f)) labels.push_back(g->label);
  if (auto g = spotter.flush()) labels.push_back(g->label);
  EXPECT_EQ(labels, (std::vector<std::string>{"come", "come"}));
  // The loop is a discontinuity (a new stream), not a run of dropped late frames.
  EXPECT_EQ(spotter.counters().discontinuities, 1u);
  EXPECT_EQ(spotter.counters().defects.count(FrameDefect::kTimeBackwards), 0u);
}

TEST(GestureSpotter, RefusesAModelOfAnotherFeatureAndBadOptions) {
  GestureDataset d;
  d.feature_name = "something_else_3d";
  d.dimension = 3;
  d.class_names = {"a", "b"};
  for (int label = 0; label < 2; ++label)
    for (int s = 0; s < 2; ++s) {
      TimeSeries t(12, 3);
      for (int i = 0; i < 12; ++i) t.frame(i)[0] = label + 0.1 * s + 0.01 * i;
      d.add(t, label);
    }
  auto other = std::make_shared<DtwClassifier>();
  other->train(d);
  EXPECT_THROW(GestureSpotter(other, GestureSpotterOptions{}), std::invalid_argument);
  EXPECT_THROW(GestureSpotter(nullptr, GestureSpotterOptions{}), std::invalid_argument);
  EXPECT_THROW(GestureSpotter(std::make_shared<DtwClassifier>(), GestureSpotterOptions{}),
               std::invalid_argument);
  GestureSpotterOptions bad;
  bad.max_duration_s = 1.0;  // below min_duration_s
  EXPECT_THROW(GestureSpotter(model(), bad), std::invalid_argument);
  bad = {};
  bad.min_moving_fraction = 1.5;
  EXPECT_THROW(GestureSpotter(model(), bad), std::invalid_argument);
  bad = {};
  bad.end_palm_travel_away_m = -0.01;
  EXPECT_THROW(GestureSpotter(model(), bad), std::invalid_argument);
}

// The end rule (GestureSpotterOptions::end_stop_*): a gesture is reported when the motion stops
// where its match ends and a brisk new movement begins; a slow start after a stop is the
// gesture going on (a pause, the turn of a wrist roll), not its end.
namespace {

struct Performed {
  std::vector<HandFrame> frames;  // up to and including the gesture's last frame
  double end_stamp = 0.0;         // the gesture's last frame
  double start_stamp = 0.0;       // its first frame
};

// An unseen signer performs `gesture` after a posture; the stream stops at its last frame.
Performed perform(const std::string& gesture, int subject, std::uint64_t seed) {
  SessionConfig c;
  c.seed = seed;
  c.subject_index = subject;
  c.gestures = gestureNames();
  c.sequence = {"3", gesture, "7"};
  SessionSimulator sim(hand(), c);
  Performed p;
  bool in_gesture = false;
  while (!sim.finished()) {
    const HandFrame f = sim.next();
    if (sim.spanStarted()) {
      if (in_gesture) break;  // the frame after the gesture
      in_gesture = sim.span().kind == GroundTruthSpan::Kind::kDynamic;
      if (in_gesture) p.start_stamp = f.stamp;
    }
    p.frames.push_back(f);
    if (in_gesture) p.end_stamp = f.stamp;
  }
  return p;
}

// Hand-made frames after `last`: the whole hand held still for `still_s`, then translated along
// x at `speed` m/s for `move_s` (a translation leaves the 21-D directions unchanged).
std::vector<HandFrame> stopThenMove(const HandFrame& last, double still_s, double speed,
                                    double move_s) {
  std::vector<HandFrame> out;
  HandFrame f = last;
  const double dt = 1.0 / 120.0;
  auto zeroVelocities = [](HandFrame* h) {
    h->palm_velocity.setZero();
    for (auto& fi : h->fingers) fi.tip_velocity.setZero();
  };
  for (double t = dt; t <= still_s + 1e-9; t += dt) {
    ++f.frame_id;
    f.stamp += dt;
    zeroVelocities(&f);
    out.push_back(f);
  }
  const Vec3 v(speed, 0.0, 0.0);
  for (double t = dt; t <= move_s + 1e-9; t += dt) {
    ++f.frame_id;
    f.stamp += dt;
    const Vec3 step = v * dt;
    f.palm_position += step;
    f.palm_velocity = v;
    for (auto& fi : f.fingers) {
      fi.tip_position += step;
      fi.tip_velocity = v;
      for (auto& j : fi.joints) j += step;
    }
    out.push_back(f);
  }
  return out;
}

struct EndRun {
  std::vector<SpottedGesture> reports;
};

EndRun feed(GestureSpotter* spotter, const std::vector<HandFrame>& a,
            const std::vector<HandFrame>& b) {
  EndRun r;
  for (const auto* part : {&a, &b})
    for (const auto& f : *part)
      if (auto g = spotter->process(f)) r.reports.push_back(*g);
  return r;
}

}  // namespace

TEST(GestureSpotterEnd, EndsWhereTheMotionStopsAndABriskMovementBegins) {
  GestureSpotterOptions stop_rule;
  stop_rule.end_quiet_stop_s = 0.0;  // the stop-and-onset rule alone (the quiet stop: below)
  for (const std::string gesture : {"grab", "no", "love"}) {
    SCOPED_TRACE(gesture);
    const Performed p = perform(gesture, 14, 51);
    GestureSpotter spotter(model(), stop_rule);
    // 0.1 s still, then away at 0.3 m/s (a transition).
    const EndRun r = feed(&spotter, p.frames, stopThenMove(p.frames.back(), 0.1, 0.3, 0.6));
    ASSERT_EQ(r.reports.size(), 1u);
    EXPECT_EQ(r.reports[0].label, gesture);
    EXPECT_EQ(spotter.counters().ended_by_stop, 1u);
    // At once: the stop, the brisk start and end_stop_confirm_s, well under 0.5 s.
    EXPECT_LE(r.reports[0].reported_stamp - p.end_stamp, 0.35);
    EXPECT_GE(r.reports[0].reported_stamp, p.end_stamp);
  }
}

TEST(GestureSpotterEnd, ASlowStartAfterAStopIsNotTheEnd) {
  const Performed p = perform("grab", 14, 51);
  GestureSpotterOptions stop_rule;
  stop_rule.end_quiet_stop_s = 0.0;  // the stop-and-onset rule alone
  GestureSpotter spotter(model(), stop_rule);
  // The same stop, then the hand picks up at 30 mm/s: under end_onset_speed, as a gesture's own
  // slow part (the rest of a roll after its turn) - no end by the stop rule; the palm-travel
  // rule (15 mm) reports it, about 0.5 s on.
  const std::vector<HandFrame> slow = stopThenMove(p.frames.back(), 0.1, 0.03, 1.0);
  const EndRun r = feed(&spotter, p.frames, slow);
  ASSERT_EQ(r.reports.size(), 1u);
  EXPECT_EQ(r.reports[0].label, "grab");
  EXPECT_EQ(spotter.counters().ended_by_stop, 0u);
  EXPECT_EQ(r.reports[0].end, SpottedGesture::End::kTravel);
  EXPECT_GE(r.reports[0].reported_stamp - p.end_stamp, 0.1 + 0.4);
  // With the quiet stop (the default): the whole grab came back to the open hand it began with,
  // so the stop ends it at once however slowly the hand moves on (a short transition).
  GestureSpotter quiet(model(), GestureSpotterOptions{});
  const EndRun q = feed(&quiet, p.frames, slow);
  ASSERT_EQ(q.reports.size(), 1u);
  EXPECT_EQ(q.reports[0].label, "grab");
  EXPECT_EQ(q.reports[0].end, SpottedGesture::End::kQuiet);
  EXPECT_LE(q.reports[0].reported_stamp - p.end_stamp, 0.35);
  // A match that does not come back (every candidate's return ratio above the bound) is not
  // ended by it.
  GestureSpotterOptions strict;
  strict.end_quiet_return_ratio = -1.0;
  GestureSpotter away(model(), strict);
  const EndRun a = feed(&away, p.frames, slow);
  ASSERT_EQ(a.reports.size(), 1u);
  EXPECT_NE(a.reports[0].end, SpottedGesture::End::kQuiet);
}

TEST(GestureSpotterEnd, AGestureHeldStillAtItsEndIsReportedOnce) {
  const Performed p = perform("one", 14, 51);
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  // No new movement at all: the hand rests (end_still_s).
  const EndRun r = feed(&spotter, p.frames, stopThenMove(p.frames.back(), 1.0, 0.0, 0.0));
  ASSERT_EQ(r.reports.size(), 1u);
  EXPECT_EQ(r.reports[0].label, "one");
  EXPECT_EQ(spotter.counters().ended_by_stop, 0u);
  EXPECT_FALSE(spotter.flush().has_value());
}

TEST(GestureSpotterEnd, DoesNotEndInsideAGestureAtItsPausesAndReversals) {
  // Shape changes hold their shape mid-way (a still pause), wrist rolls stop at each turn; a
  // window ending there can match its class, and the hand then picks up again slowly. No
  // report may come out before the gesture is over, and the open-end check must have seen the
  // partial matches.
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  SessionConfig c;
  c.seed = 52;
  c.subject_index = 18;
  c.gestures = gestureNames();
  c.sequence = {"3", "one", "2", "no", "idle", "four", "5", "love", "8", "come", "good", "1"};
  SessionSimulator sim(hand(), c);
  std::vector<FrameSpan> truth;
  std::vector<double> truth_end;
  std::vector<SpottedGesture> reports;
  bool in_gesture = false;
  double previous = 0.0;
  while (!sim.finished()) {
    const HandFrame f = sim.next();
    if (sim.spanStarted()) {
      if (in_gesture) truth_end.push_back(previous);
      in_gesture = sim.span().kind == GroundTruthSpan::Kind::kDynamic;
      if (in_gesture)
        truth.push_back({sim.span().first_frame_id, sim.span().last_frame_id, sim.span().label});
    }
    previous = f.stamp;
    if (auto g = spotter.process(f)) reports.push_back(*g);
  }
  if (auto g = spotter.flush()) reports.push_back(*g);
  ASSERT_EQ(truth.size(), truth_end.size());
  std::vector<FrameSpan> spans;
  for (const auto& g : reports) {
    spans.push_back({g.first_frame_id, g.last_frame_id, g.label});
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (g.last_frame_id >= truth[k].first_frame_id &&
          g.first_frame_id <= truth[k].last_frame_id) {
        EXPECT_GE(g.reported_stamp, truth_end[k] - 0.3)
            << g.label << " reported " << truth_end[k] - g.reported_stamp << " s before its end";
      }
    }
  }
  const SpottingScore s = scoreSpotting(truth, spans);
  EXPECT_EQ(s.correct, static_cast<int>(truth.size()));
  EXPECT_EQ(s.false_alarms, 0);
  EXPECT_GT(spotter.counters().ended_by_stop, 0u);
  EXPECT_GT(spotter.counters().partial_candidates, 0u);
}

TEST(GestureSpotterEnd, ARestEndsOnlyAWholeGesture) {
  // A shape-change gesture holds its shape still halfway (5 -> 1, held, -> 5): a match of its
  // first half, followed by that rest, must not be reported as the gesture. With every
  // candidate judged partial (end_complete_ratio out of reach) the same rest after the whole
  // gesture reports nothing; the candidate waits (here for the end of the stream).
  const Performed p = perform("one", 14, 51);
  GestureSpotterOptions partial;
  partial.end_complete_ratio = 1e9;
  GestureSpotter spotter(model(), partial);
  const EndRun r = feed(&spotter, p.frames, stopThenMove(p.frames.back(), 1.0, 0.0, 0.0));
  EXPECT_TRUE(r.reports.empty());
  const std::optional<SpottedGesture> waiting = spotter.flush();
  ASSERT_TRUE(waiting.has_value());
  EXPECT_EQ(waiting->label, "one");
  // The same rest after a whole gesture ends it (AGestureHeldStillAtItsEndIsReportedOnce).
  GestureSpotter whole(model(), GestureSpotterOptions{});
  EXPECT_EQ(feed(&whole, p.frames, stopThenMove(p.frames.back(), 1.0, 0.0, 0.0)).reports.size(),
            1u);
}

TEST(GestureReturnRatio, ZeroWhenAMovementComesBackOneWhenItEndsFarthest) {
  auto series = [](const std::vector<double>& x) {
    TimeSeries s(0, 2);
    for (double v : x) {
      const double f[2] = {v, 0.5 * v};
      s.append(f);
    }
    return s;
  };
  EXPECT_DOUBLE_EQ(gestureReturnRatio(series({0, 1, 2, 1, 0})), 0.0);  // out and back
  EXPECT_DOUBLE_EQ(gestureReturnRatio(series({0, -1, 1, 2})), 1.0);    // ends at its farthest
  EXPECT_NEAR(gestureReturnRatio(series({0, -2, 2, 1})), 0.5, 1e-12);  // on its way back
  EXPECT_DOUBLE_EQ(gestureReturnRatio(series({3, 3, 3})), 0.0);        // no movement
  EXPECT_DOUBLE_EQ(gestureReturnRatio(series({3})), 0.0);
}

TEST(GestureSpotterEnd, PalmTravelAtTheTurnOfARollDoesNotEndAPartialMatch) {
  // A wrist roll cut at its second turn (0 -> -45 -> +45 deg, at ~70 % of the gesture): its
  // match ends far from where it began. The hand then drifts on slowly (no brisk onset, never
  // still), its palm 24 mm away: as far as the palm goes while the wrist rolls, short of
  // end_palm_travel_away_m. With every candidate partial (end_complete_ratio out of reach), the
  // plain palm-travel rule would report it; the return-ratio rule keeps it waiting.
  const Performed p = perform("love", 14, 51);
  const double turn = p.start_stamp + 0.7 * (p.end_stamp - p.start_stamp);
  std::vector<HandFrame> cut;
  for (const HandFrame& f : p.frames)
    if (f.stamp <= turn) cut.push_back(f);
  const std::vector<HandFrame> drift = stopThenMove(cut.back(), 0.1, 0.02, 1.2);
  GestureSpotterOptions partial;
  partial.end_complete_ratio = 1e9;
  GestureSpotterOptions plain = partial;
  plain.end_travel_return_ratio = 0.0;  // off
  GestureSpotter with_plain(model(), plain);
  const EndRun r_plain = feed(&with_plain, cut, drift);
  ASSERT_EQ(r_plain.reports.size(), 1u);
  EXPECT_EQ(r_plain.reports[0].label, "love");
  EXPECT_EQ(r_plain.reports[0].end, SpottedGesture::End::kTravel);
  GestureSpotter with_rule(model(), partial);
  EXPECT_TRUE(feed(&with_rule, cut, drift).reports.empty());
  ASSERT_TRUE(with_rule.pending().has_value());
  EXPECT_EQ(with_rule.pending()->label, "love");
  // Farther on (a transition to the next sign), the palm travel ends it after all.
  GestureSpotter far(model(), partial);
  const EndRun r_far = feed(&far, cut, stopThenMove(cut.back(), 0.1, 0.02, 2.0));
  ASSERT_EQ(r_far.reports.size(), 1u);
  EXPECT_EQ(r_far.reports[0].end, SpottedGesture::End::kTravel);
}

TEST(GestureSpotter, TheWindowObserverSeesEveryWindowGivenToTheDtw) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  std::uint64_t seen = 0, rejected = 0;
  spotter.setWindowObserver([&](const SpotterWindow& w) {
    ++seen;
    ASSERT_NE(w.series, nullptr);
    ASSERT_NE(w.prediction, nullptr);
    EXPECT_LE(w.first_frame_id, w.last_frame_id);
    EXPECT_LE(w.first_stamp, w.last_stamp);
    EXPECT_EQ(w.prediction->rejected, w.prediction->distance > w.prediction->threshold);
    if (w.prediction->rejected) ++rejected;
  });
  spot({"3", "one", "idle", "no", "7"}, 12, 71, &spotter);
  EXPECT_GT(seen, 0u);
  EXPECT_EQ(seen, spotter.counters().windows_classified);
  EXPECT_EQ(rejected, spotter.counters().windows_rejected);
}

namespace {

// `p`'s gesture (from just before its first frame) moved in time to follow `after` at once.
std::vector<HandFrame> followAtOnce(const std::vector<HandFrame>& after, const Performed& p) {
  std::vector<HandFrame> out;
  const double lead = 0.1;  // s of the hold before the gesture
  const HandFrame& last = after.back();
  double shift = 0.0;
  std::int64_t id_shift = 0;
  for (const HandFrame& f : p.frames) {
    if (f.stamp < p.start_stamp - lead) continue;
    if (out.empty()) {
      shift = last.stamp + 1.0 / 120.0 - f.stamp;
      id_shift = last.frame_id + 1 - f.frame_id;
    }
    HandFrame g = f;
    g.stamp += shift;
    g.frame_id += id_shift;
    out.push_back(g);
  }
  return out;
}

double isolatedScore(const Performed& p) {
  GestureSpotter spotter(model(), GestureSpotterOptions{});
  const EndRun r = feed(&spotter, p.frames, stopThenMove(p.frames.back(), 1.0, 0.0, 0.0));
  return r.reports.size() == 1 ? r.reports[0].score : -1.0;
}

}  // namespace

TEST(GestureSpotterRepeat, TheSameGestureRightAfterItsReportMustFitBetter) {
  // A gesture's tail, the transition and a held posture of its own handshape (4 after "four")
  // can match the gesture again, starting right where its report ended. The same label starting
  // within repeat_gap_s of a report counts only if it fits better (then the first report was
  // the wrong part, e.g. a match of the transition into the gesture). Here: two signers' "grab"
  // back to back, the better one first, then the worse one first.
  const Performed a = perform("grab", 14, 51), b = perform("grab", 13, 57);
  const double sa = isolatedScore(a), sb = isolatedScore(b);
  ASSERT_GT(sa, 0.0);
  ASSERT_GT(sb, 0.0);
  ASSERT_GT(std::abs(sa - sb), 0.1) << "the test needs two clearly different fits";
  const Performed& better = sa < sb ? a : b;
  const Performed& worse = sa < sb ? b : a;
  auto run = [](const Performed& first, const Performed& second, double gap) {
    GestureSpotterOptions o;
    o.repeat_gap_s = gap;
    GestureSpotter spotter(model(), o);
    std::vector<HandFrame> stream = first.frames;
    const std::vector<HandFrame> next = followAtOnce(first.frames, second);
    stream.insert(stream.end(), next.begin(), next.end());
    const EndRun r = feed(&spotter, stream, stopThenMove(stream.back(), 1.0, 0.0, 0.0));
    return r.reports;
  };
  // The trimmed matches of the two lie ~1.1 s apart here (still ends trimmed: the first ends
  // ~0.45 s before its last frame, the second starts slowly); a gesture's tail matched again
  // starts within 0.6 s of the report (simulated signers s20-s29, s70-s79, s140-s149).
  const double gap = 1.5;
  const auto suppressed = run(better, worse, gap);
  ASSERT_EQ(suppressed.size(), 1u);
  EXPECT_EQ(suppressed[0].label, "grab");
  EXPECT_LT(suppressed[0].last_stamp, better.end_stamp + 0.5);  // the first one
  EXPECT_EQ(run(better, worse, -1.0).size(), 2u);               // the rule off: both
  const auto both = run(worse, better, gap);
  ASSERT_EQ(both.size(), 2u);  // the better second one is reported too
  EXPECT_EQ(both[1].label, "grab");
  EXPECT_LT(both[1].score, both[0].score);
}
