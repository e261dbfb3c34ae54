// The dynamic-gesture recording session (record/gesture_capture.h): one frame every 0.2 s
// after the operator's start, 30 frames, the thesis' pre-processing deciding acceptance, with
// the reason on refusal; stop, resume; and simulated recordings as the training tools see them.
#include <gtest/gtest.h>

#include <cmath>

#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/record/gesture_capture.h"
#include "sign_hand/sim/gesture_recording.h"
#include "sign_hand/sim/hand_model.h"
#include "test_record_frames.h"

using namespace sign_hand::core;
namespace sim = sign_hand::sim;

namespace {

GestureCaptureConfig smallConfig() {
  GestureCaptureConfig c;
  c.subject = "p01";
  c.gestures = {"click", "come"};
  c.samples_per_gesture = 2;
  return c;
}

// The bend of the index and middle at time t since the start: still for `still_s`, then a
// bend and release over 5 s (a capture spans 5.8 s).
double bend(double t, double still_s) {
  if (t < still_s) return 0.0;
  const double u = std::min((t - still_s) / 5.0, 1.0);
  return 0.9 * std::sin(M_PI * u);
}

// Runs one capture at 120 fps from a start; `invalid(k)` says which captured frame k (0..29)
// the device loses. Returns the events from the start on.
template <class Invalid>
RecordEvents capture(GestureCapture& s, std::int64_t* id, double still_s, Invalid invalid) {
  RecordEvents all = s.onStart();
  const double t0 = test::stillFrame(*id).stamp;
  for (int i = 0; i < 120 * 7; ++i) {
    const std::int64_t fid = (*id)++;
    const double t = test::stillFrame(fid).stamp - t0;
    const int k = static_cast<int>(std::lround(t / 0.2));
    HandFrame f = invalid(k) && std::fabs(t - 0.2 * k) < 0.004
                      ? test::invalidFrame(fid)
                      : test::bentFrame(fid, bend(t, still_s));
    RecordEvents ev = s.onFrame(f);
    bool end = false;
    for (auto& e : ev) {
      end = end || e.kind == RecordEventKind::kAccepted || e.kind == RecordEventKind::kRefused;
      all.push_back(std::move(e));
    }
    if (end) break;
  }
  return all;
}

const RecordEvent* find(const RecordEvents& events, RecordEventKind kind) {
  for (const auto& e : events)
    if (e.kind == kind) return &e;
  return nullptr;
}

bool none(int) { return false; }

}  // namespace

TEST(GestureCapture, TakesThirtyFramesOneEveryFifthOfASecondAfterTheStart) {
  GestureCapture s(smallConfig(), RecordedCounts());
  RecordEvents first = s.begin();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_NE(first[0].text.find("[1/4] 'click' sample 1/2: perform 'click'; publish ~start"),
            std::string::npos)
      << first[0].text;
  std::int64_t id = 1;
  for (int i = 0; i < 240; ++i)
    EXPECT_TRUE(s.onFrame(test::stillFrame(id++)).empty()) << "nothing before ~start";
  RecordEvents ev = capture(s, &id, 0.0, none);
  ASSERT_NE(find(ev, RecordEventKind::kStarted), nullptr);
  const RecordEvent* acc = find(ev, RecordEventKind::kAccepted);
  ASSERT_NE(acc, nullptr) << (find(ev, RecordEventKind::kRefused)
                                  ? find(ev, RecordEventKind::kRefused)->text
                                  : "");
  ASSERT_EQ(acc->sample.size(), 30u);
  for (std::size_t k = 1; k < acc->sample.size(); ++k)
    EXPECT_NEAR(acc->sample[k].frame.stamp - acc->sample[k - 1].frame.stamp, 0.2, 0.5 / 120.0)
        << "frame " << k;
  for (const auto& f : acc->sample) {
    EXPECT_EQ(f.label, "click");
    EXPECT_EQ(f.position, "free");
    EXPECT_EQ(f.sample, 0);
  }
  EXPECT_NE(acc->note.find("dynamic subject=p01 label=click sample=0 frames=30"), std::string::npos)
      << acc->note;
  const RecordEvent* next = find(ev, RecordEventKind::kPrompt);
  ASSERT_NE(next, nullptr);
  EXPECT_NE(next->text.find("[2/4] 'click' sample 2/2"), std::string::npos) << next->text;
  int progress = 0;
  for (const auto& e : ev) progress += e.kind == RecordEventKind::kProgress;
  EXPECT_EQ(progress, 5) << "at 5, 10, 15, 20, 25 frames";
}

TEST(GestureCapture, RefusesTooManyInvalidFramesWithTheCounts) {
  GestureCapture s(smallConfig(), RecordedCounts());
  s.begin();
  std::int64_t id = 1;
  // Seven of 30 frames lost (23 %), at the ends and in runs of at most 3: only the 20 % check
  // fails.
  RecordEvents ev =
      capture(s, &id, 0.0, [](int k) { return k < 2 || k > 27 || (k >= 10 && k < 13); });
  const RecordEvent* refused = find(ev, RecordEventKind::kRefused);
  ASSERT_NE(refused, nullptr);
  EXPECT_NE(refused->text.find(
                "refused, 7 of 30 frames invalid (23 %: not_valid=7) > 20 % allowed; asking again"),
            std::string::npos)
      << refused->text;
  EXPECT_NE(find(ev, RecordEventKind::kPrompt)->text.find("[1/4] 'click' sample 1/2"),
            std::string::npos);
  EXPECT_EQ(s.refused(), 1u);
}

TEST(GestureCapture, RefusesALongInteriorDropoutAndTooMuchStillness) {
  GestureCaptureConfig c = smallConfig();
  c.max_invalid_fraction = 0.5;  // let the pre-processing rules decide
  GestureCapture s(c, RecordedCounts());
  s.begin();
  std::int64_t id = 1;
  RecordEvents ev = capture(s, &id, 0.0, [](int k) { return k >= 8 && k < 14; });
  const RecordEvent* refused = find(ev, RecordEventKind::kRefused);
  ASSERT_NE(refused, nullptr);
  EXPECT_NE(refused->text.find("pre-processing: invalid_run_too_long"), std::string::npos)
      << refused->text;

  // Still for the first 2.4 s of a 5.8 s capture: trimming would remove 12 of 30 frames.
  ev = capture(s, &id, 2.4, none);
  refused = find(ev, RecordEventKind::kRefused);
  ASSERT_NE(refused, nullptr);
  EXPECT_NE(refused->text.find("pre-processing: trimmed_too_much"), std::string::npos)
      << refused->text;

  // A little stillness is trimmed and accepted.
  ev = capture(s, &id, 0.6, none);
  const RecordEvent* acc = find(ev, RecordEventKind::kAccepted);
  ASSERT_NE(acc, nullptr) << (find(ev, RecordEventKind::kRefused)
                                  ? find(ev, RecordEventKind::kRefused)->text
                                  : "");
  EXPECT_EQ(acc->sample.size(), 30u) << "kept raw; the tools pre-process when they read";
  EXPECT_EQ(s.refused(), 2u);
}

TEST(GestureCapture, StopDiscardsTheCaptureAndAsksAgain) {
  GestureCapture s(smallConfig(), RecordedCounts());
  s.begin();
  std::int64_t id = 1;
  s.onStart();
  for (int i = 0; i < 60; ++i) s.onFrame(test::bentFrame(id++, 0.01 * i));
  ASSERT_TRUE(s.capturing());
  RecordEvents ev = s.onStop();
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, RecordEventKind::kCancelled);
  EXPECT_NE(ev[0].text.find("after 3 of 30 frames"), std::string::npos) << ev[0].text;
  EXPECT_NE(ev[1].text.find("[1/4] 'click' sample 1/2"), std::string::npos);
  EXPECT_FALSE(s.capturing());
  EXPECT_TRUE(s.onFrame(test::stillFrame(id++)).empty());
}

TEST(GestureCapture, ResumesAfterTheSamplesInTheFile) {
  std::vector<LabelledFrame> in_file;
  for (int sample : {0, 1, 4})
    for (int k = 0; k < 30; ++k) {
      LabelledFrame lf;
      lf.frame = test::stillFrame(k);
      lf.subject = "p01";
      lf.label = sample == 4 ? "come" : "click";
      lf.position = "free";
      lf.sample = sample;
      in_file.push_back(lf);
    }
  GestureCapture s(smallConfig(), RecordedCounts(in_file, "p01"));
  ASSERT_EQ(s.plan().size(), 1u);
  EXPECT_EQ(s.plan()[0].label, "come");
  EXPECT_EQ(s.plan()[0].sample, 5) << "after the highest sample index in the file";
  EXPECT_EQ(s.plan()[0].number, 2);
  RecordEvents first = s.begin();
  EXPECT_EQ(first[0].text, "resuming subject 'p01': 3 of 4 samples already in the file");
  EXPECT_NE(first[1].text.find("[4/4] 'come' sample 2/2"), std::string::npos) << first[1].text;
}

// Simulated recordings (the simulator's gesture files, already one frame every 0.2 s) fed to
// the capture: it accepts exactly the samples the training tools keep.
TEST(GestureCapture, AgreesWithTheTrainingToolsOnSimulatedRecordings) {
  const sim::HandModel model =
      sim::HandModel::load(std::string(SIGN_HAND_SOURCE_DIR) + "/urdf/human_hand.urdf");
  sim::GestureRecordingConfig rc;
  rc.first_subject = 3;
  rc.subjects = 1;
  rc.samples_per_subject = 2;
  rc.seed = 7;
  const std::vector<LabelledFrame> rows = sim::generateGestureRecordings(model, rc);
  const std::vector<GestureRecording> recordings = groupGestureRecordings(rows);
  GestureCaptureConfig c;
  c.subject = "p01";
  c.max_invalid_fraction = 1.0;  // the tools have no such check
  int accepted = 0, kept_by_tools = 0;
  for (const GestureRecording& r : recordings) {
    // A capture of its own per recording: a session prompts the gestures in order.
    GestureCaptureConfig one = c;
    one.gestures = {r.label};
    GestureCapture cap(one, RecordedCounts());
    cap.begin();
    cap.onStart();
    RecordEvents ev;
    for (const HandFrame& f : r.frames) {
      RecordEvents e = cap.onFrame(f);
      ev.insert(ev.end(), e.begin(), e.end());
    }
    const bool acc = find(ev, RecordEventKind::kAccepted) != nullptr;
    const bool tools = prepareGestures({r}, {r.label}).data.size() == 1;
    EXPECT_EQ(acc, tools) << r.label << " #" << r.sample;
    accepted += acc;
    kept_by_tools += tools;
  }
  EXPECT_EQ(accepted, kept_by_tools);
  EXPECT_GE(accepted, static_cast<int>(recordings.size()) * 8 / 10)
      << "most simulated samples are usable";
}
