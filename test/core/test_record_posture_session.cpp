// The static-posture recording session (record/posture_session.h): prompt order, progress,
// the prepare countdown, refusal and retry, the operator's start and stop, resuming.
#include <gtest/gtest.h>

#include <stdexcept>

#include "sign_hand/record/posture_session.h"
#include "test_record_frames.h"

using namespace sign_hand::core;

namespace {

PostureSessionConfig smallConfig() {
  PostureSessionConfig c;
  c.subject = "p01";
  c.labels = {"1", "2"};
  c.positions = {"centre", "up"};
  c.frames_per_position = 10;
  c.prepare_s = 0.1;
  c.max_unusable_fraction = 0.3;
  c.progress_every = 5;
  return c;
}

// Feeds frames from `*id` on until an event of `kind` appears (or `limit` frames); returns
// all events seen.
template <class MakeFrame>
RecordEvents feedUntil(PostureSession& s, std::int64_t* id, RecordEventKind kind, MakeFrame make,
                       int limit = 1000) {
  RecordEvents all;
  for (int i = 0; i < limit; ++i) {
    RecordEvents ev = s.onFrame(make((*id)++));
    bool hit = false;
    for (auto& e : ev) {
      hit = hit || e.kind == kind;
      all.push_back(std::move(e));
    }
    if (hit) return all;
  }
  ADD_FAILURE() << "no " << recordEventKindName(kind) << " event after " << limit << " frames";
  return all;
}

const RecordEvent* find(const RecordEvents& events, RecordEventKind kind) {
  for (const auto& e : events)
    if (e.kind == kind) return &e;
  return nullptr;
}

}  // namespace

TEST(PostureSession, PromptsEveryPostureAtEveryPositionInTheThesisOrder) {
  PostureSession s(smallConfig(), RecordedCounts());
  RecordEvents first = s.begin();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].kind, RecordEventKind::kPrompt);
  EXPECT_NE(first[0].text.find("[1/4] '1' at 'centre': sign '1' at position 'centre', 10 frames"),
            std::string::npos)
      << first[0].text;
  std::int64_t id = 1;
  std::vector<std::pair<std::string, std::string>> order;
  while (!s.finished()) {
    RecordEvents ev = feedUntil(s, &id, RecordEventKind::kAccepted,
                                [](std::int64_t i) { return test::stillFrame(i); });
    const RecordEvent* acc = find(ev, RecordEventKind::kAccepted);
    ASSERT_NE(acc, nullptr);
    ASSERT_EQ(acc->sample.size(), 10u);
    for (const auto& f : acc->sample) {
      EXPECT_EQ(f.subject, "p01");
      EXPECT_EQ(f.label, acc->sample[0].label);
      EXPECT_EQ(f.sample, 0);
    }
    EXPECT_NE(acc->note.find("label=" + acc->sample[0].label), std::string::npos) << acc->note;
    order.emplace_back(acc->sample[0].label, acc->sample[0].position);
  }
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"1", "centre"}, {"1", "up"}, {"2", "centre"}, {"2", "up"}};
  EXPECT_EQ(order, expected);
  EXPECT_EQ(s.accepted(), 4u);
  EXPECT_TRUE(s.onFrame(test::stillFrame(id)).empty()) << "nothing happens after the end";
}

TEST(PostureSession, ReportsProgressAndWaitsThePrepareTimeForAUsableHand) {
  PostureSession s(smallConfig(), RecordedCounts());
  s.begin();
  std::int64_t id = 1;
  // 0.1 s of prepare time = 12 frames at 120 fps; invalid frames after it do not start.
  for (int i = 0; i < 12; ++i)
    EXPECT_TRUE(s.onFrame(test::stillFrame(id++)).empty()) << "frame " << i;
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(s.onFrame(test::invalidFrame(id++)).empty());
  RecordEvents ev = s.onFrame(test::stillFrame(id++));
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, RecordEventKind::kStarted);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(s.onFrame(test::stillFrame(id++)).empty());
  ev = s.onFrame(test::stillFrame(id++));
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, RecordEventKind::kProgress);
  EXPECT_EQ(ev[0].text, "Sign '1' at position 'centre' - hold still; 5/10 frames");
}

TEST(PostureSession, RefusesABlockWithTooManyUnusableFramesAndAsksAgain) {
  PostureSession s(smallConfig(), RecordedCounts());
  s.begin();
  std::int64_t id = 1;
  feedUntil(s, &id, RecordEventKind::kStarted, [](std::int64_t i) { return test::stillFrame(i); });
  // The started frame was still; then 4 moving of the remaining 9: 4/10 > 30 %.
  RecordEvents ev;
  for (int i = 0; i < 9; ++i) {
    RecordEvents e = s.onFrame(i < 4 ? test::movingFrame(id++) : test::stillFrame(id++));
    ev.insert(ev.end(), e.begin(), e.end());
  }
  const RecordEvent* refused = find(ev, RecordEventKind::kRefused);
  ASSERT_NE(refused, nullptr);
  EXPECT_NE(refused->text.find(
                "refused, 4 of 10 frames unusable (40 %: moving=4) > 30 % allowed; asking again"),
            std::string::npos)
      << refused->text;
  EXPECT_EQ(find(ev, RecordEventKind::kAccepted), nullptr);
  const RecordEvent* again = find(ev, RecordEventKind::kPrompt);
  ASSERT_NE(again, nullptr);
  EXPECT_NE(again->text.find("[1/4] '1' at 'centre'"), std::string::npos) << again->text;
  EXPECT_EQ(s.refused(), 1u);

  // Invalid frames count too, per reason; exactly the threshold (3 of 10) is accepted.
  ev = feedUntil(s, &id, RecordEventKind::kStarted,
                 [](std::int64_t i) { return test::stillFrame(i); });
  for (int i = 0; i < 9; ++i) {
    RecordEvents e = s.onFrame(i < 2 ? test::invalidFrame(id++)
                                     : (i == 2 ? test::movingFrame(id++) : test::stillFrame(id++)));
    ev.insert(ev.end(), e.begin(), e.end());
  }
  const RecordEvent* acc = find(ev, RecordEventKind::kAccepted);
  ASSERT_NE(acc, nullptr);
  EXPECT_NE(acc->text.find("3 of 10 frames unusable (30 %: not_valid=2 moving=1)"),
            std::string::npos)
      << acc->text;
  EXPECT_EQ(acc->sample.size(), 10u) << "the raw frames are kept, invalid ones included";
  EXPECT_EQ(acc->sample[0].sample, 0) << "a refused block does not use up a sample index";
}

TEST(PostureSession, OperatorStartsAndStopsBlocks) {
  PostureSessionConfig c = smallConfig();
  c.operator_start = true;
  PostureSession s(c, RecordedCounts());
  EXPECT_NE(s.begin()[0].text.find("publish ~start when ready"), std::string::npos);
  std::int64_t id = 1;
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(s.onFrame(test::stillFrame(id++)).empty());
  EXPECT_TRUE(s.onStart().empty());
  EXPECT_EQ(s.onFrame(test::stillFrame(id++)).at(0).kind, RecordEventKind::kStarted);
  s.onFrame(test::stillFrame(id++));
  EXPECT_EQ(s.onStart().at(0).kind, RecordEventKind::kInfo)
      << "start while recording is ignored, with a message";
  RecordEvents stop = s.onStop();
  ASSERT_EQ(stop.size(), 2u);
  EXPECT_EQ(stop[0].kind, RecordEventKind::kCancelled);
  EXPECT_NE(stop[0].text.find("stopped by the operator after 2 of 10 frames"), std::string::npos)
      << stop[0].text;
  EXPECT_EQ(stop[1].kind, RecordEventKind::kPrompt);
  EXPECT_TRUE(s.onFrame(test::stillFrame(id++)).empty()) << "waits for the next start";
  s.onStart();
  RecordEvents ev = feedUntil(s, &id, RecordEventKind::kAccepted,
                              [](std::int64_t i) { return test::stillFrame(i); });
  EXPECT_EQ(find(ev, RecordEventKind::kAccepted)->sample.size(), 10u);
}

TEST(PostureSession, ResumesWithWhatTheFileLacks) {
  std::vector<LabelledFrame> in_file;
  auto add = [&](const std::string& subject, const std::string& label, const std::string& position,
                 int sample, int n) {
    for (int i = 0; i < n; ++i) {
      LabelledFrame lf;
      lf.frame = test::stillFrame(i);
      lf.subject = subject;
      lf.label = label;
      lf.position = position;
      lf.sample = sample;
      in_file.push_back(lf);
    }
  };
  add("p01", "1", "centre", 0, 10);  // complete
  add("p01", "1", "up", 0, 4);       // the frame count was raised since: 6 missing
  add("p02", "2", "centre", 0, 10);  // someone else's
  PostureSession s(smallConfig(), RecordedCounts(in_file, "p01"));
  ASSERT_EQ(s.plan().size(), 3u);
  EXPECT_EQ(s.itemsAlreadyDone(), 1u);
  EXPECT_EQ(s.plan()[0].label, "1");
  EXPECT_EQ(s.plan()[0].position, "up");
  EXPECT_EQ(s.plan()[0].frames, 6);
  EXPECT_EQ(s.plan()[0].sample, 1);
  EXPECT_EQ(s.plan()[1].label, "2");
  EXPECT_EQ(s.plan()[1].position, "centre");
  EXPECT_EQ(s.plan()[1].frames, 10);
  RecordEvents first = s.begin();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].text, "resuming subject 'p01': 1 of 4 blocks already in the file");
  EXPECT_NE(first[1].text.find("[2/4] '1' at 'up'"), std::string::npos) << first[1].text;
  EXPECT_NE(first[1].text.find("(4 frames already in the file)"), std::string::npos)
      << first[1].text;

  // Everything recorded: the session is finished from the start.
  add("p01", "1", "up", 1, 6);
  add("p01", "2", "centre", 0, 10);
  add("p01", "2", "up", 0, 12);
  PostureSession done(smallConfig(), RecordedCounts(in_file, "p01"));
  EXPECT_TRUE(done.finished());
  EXPECT_EQ(done.begin().back().kind, RecordEventKind::kFinished);
}

TEST(PostureSession, RefusesBadConfigurationNamingTheField) {
  auto expectBad = [](PostureSessionConfig c, const std::string& field) {
    try {
      PostureSession s(c, RecordedCounts());
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field, 0), 0u) << e.what();
    }
  };
  PostureSessionConfig c = smallConfig();
  c.subject = "";
  expectBad(c, "subject");
  c = smallConfig();
  c.labels = {};
  expectBad(c, "labels");
  c.labels = {"1", "1"};
  expectBad(c, "labels");
  c.labels = {"a,b"};
  expectBad(c, "labels");
  c = smallConfig();
  c.frames_per_position = 0;
  expectBad(c, "frames_per_position");
  c = smallConfig();
  c.max_unusable_fraction = 1.5;
  expectBad(c, "max_unusable_fraction");
  c = smallConfig();
  c.positions = {};
  PostureSession thesis(c, RecordedCounts());
  EXPECT_EQ(thesis.plan().size(), 10u) << "no positions: the thesis' five";
}
