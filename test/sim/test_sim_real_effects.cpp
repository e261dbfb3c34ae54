// The real-recording effects of issue 10 item 6 (docs/simulator.md): hand-type flips, short
// recordings of averaged frames, occlusion guesses and per-posture handshape habits; each
// switchable, seeded, on a stream of its own, and what the training pipeline does with them.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/preprocess/frame_validation.h"
#include "sign_hand/sim/leap_simulator.h"
#include "sign_hand/sim/occlusion_guesses.h"
#include "sign_hand/sim/posture_library.h"
#include "sign_hand/sim/posture_solver.h"
#include "sign_hand/sim/session_simulator.h"
#include "sign_hand/sim/static_dataset.h"
#include "test_human_hand.h"

using namespace sign_hand::core;
using namespace sign_hand::sim;

namespace {

const HandModel& model() { return sign_hand::test::humanHand(); }

using Group = std::tuple<std::string, std::string, std::string, int>;
Group groupOf(const LabelledFrame& f) { return {f.subject, f.label, f.position, f.sample}; }

bool finite(const HandJoints& joints) {
  for (const auto& finger : joints)
    for (const Vec3& j : finger)
      if (!j.allFinite()) return false;
  return true;
}

}  // namespace

TEST(SimRealEffects, NamesSwitchTheEffectsOnAndUnknownNamesAreRefused) {
  StaticDatasetConfig c;
  EXPECT_EQ(realEffectsName(c), "");
  enableRealEffects(c, {"short_recordings", "posture_styles"});
  EXPECT_FALSE(c.tracking.hand_type_flips);
  EXPECT_TRUE(c.short_recordings.enabled);
  EXPECT_FALSE(c.tracking.occlusion_guesses);
  EXPECT_TRUE(c.variation.posture_styles);
  EXPECT_EQ(realEffectsName(c), "short_recordings,posture_styles");
  StaticDatasetConfig all;
  enableRealEffects(all, {"all"});
  EXPECT_EQ(realEffectsName(all),
            "hand_type_flips,short_recordings,occlusion_guesses,posture_styles,"
            "orientation_habits");
  try {
    enableRealEffects(c, {"palms_away"});
    FAIL() << "an unknown effect was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("palms_away"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("occlusion_guesses"), std::string::npos) << e.what();
  }
  // The plain sets' provenance header has no effects line.
  for (const auto& line : describeDataset(StaticDatasetConfig{}))
    EXPECT_EQ(line.find("real-recording"), std::string::npos) << line;
}

TEST(SimRealEffects, HandTypeFlipsAreShortRunsInABoundedShareOfFrames) {
  StaticDatasetConfig c;
  c.subjects = 3;
  c.labels = {"0", "C", "L"};
  c.frames_per_position = 240;
  const auto plain = generateStaticDataset(model(), c);
  enableRealEffects(c, {"hand_type_flips"});
  const auto flipped = generateStaticDataset(model(), c);
  ASSERT_EQ(plain.size(), flipped.size());
  std::size_t valid = 0, flips = 0, runs = 0, recordings_with_flip = 0;
  std::set<Group> with_flip;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const HandFrame& p = plain[i].frame;
    const HandFrame& f = flipped[i].frame;
    ASSERT_EQ(p.valid, f.valid);  // flips leave dropouts where they were (own stream)
    if (!f.valid) continue;
    ++valid;
    // Everything but the hand type and the palm normal is as in the plain set.
    EXPECT_EQ(p.palm_position, f.palm_position);
    EXPECT_EQ(p.fingers[2].tip_position, f.fingers[2].tip_position);
    if (f.side != p.side) {
      ++flips;
      with_flip.insert(groupOf(flipped[i]));
      EXPECT_NEAR((f.palm_normal + p.palm_normal).norm(), 0.0, 1e-12);  // turned over
      const bool starts = i == 0 || !flipped[i - 1].frame.valid ||
                          flipped[i - 1].frame.side == plain[i - 1].frame.side;
      runs += starts;
    } else {
      EXPECT_EQ(p.palm_normal, f.palm_normal);
    }
  }
  recordings_with_flip = with_flip.size();
  const double share = static_cast<double>(flips) / static_cast<double>(valid);
  // 0.3 runs/s of 0.03-0.3 s: about 5 % of the frames; bounds leave room for chance.
  EXPECT_GT(share, 0.01) << flips << " of " << valid;
  EXPECT_LT(share, 0.12) << flips << " of " << valid;
  EXPECT_GT(runs, 5u);
  EXPECT_LT(static_cast<double>(flips) / static_cast<double>(runs), 0.3 * 120.0 + 1.0);
  EXPECT_GT(recordings_with_flip, 3u);

  // The training pipeline drops the flipped frames and counts them; none in the plain set.
  PostureDatasetReport plain_report, flipped_report;
  buildPostureDataset(plain, {}, {}, &plain_report);
  buildPostureDataset(flipped, {}, {}, &flipped_report);
  EXPECT_EQ(plain_report.frames_side_flipped, 0u);
  EXPECT_GT(flipped_report.frames_side_flipped, 0u);
  EXPECT_LE(flipped_report.frames_side_flipped, flips);
  EXPECT_NE(flipped_report.summary().find("side_flipped="), std::string::npos);
}

TEST(SimRealEffects, PipelineDropsFramesOfTheOtherHandTypeAndCountsThem) {
  StaticDatasetConfig c;
  c.subjects = 1;
  c.labels = {"5"};
  c.positions = {"centre"};
  c.frames_per_position = 30;
  c.tracking.enabled = false;  // perfect frames: every one valid and still
  auto frames = generateStaticDataset(model(), c);
  ASSERT_EQ(frames.size(), 30u);
  const HandSide side = frames.front().frame.side;
  const HandSide other = side == HandSide::kLeft ? HandSide::kRight : HandSide::kLeft;
  for (int i : {4, 5, 17}) frames[static_cast<std::size_t>(i)].frame.side = other;
  frames[20].frame.side = HandSide::kUnknown;  // not a flip: kept
  PostureDatasetReport report;
  PostureDatasetOptions o;
  o.block_seconds = 0.0;
  o.block_size = 1;
  const PostureDataset d = buildPostureDataset(frames, {}, o, &report);
  EXPECT_EQ(report.frames_side_flipped, 3u);
  EXPECT_EQ(d.size(), 27u);
  EXPECT_EQ(report.frames_averaged, 27u);
}

TEST(SimRealEffects, ShortRecordingsHaveTheirOwnLengthsOfAveragedFrames) {
  StaticDatasetConfig c;
  c.subjects = 2;
  c.recordings_per_position = 3;
  enableRealEffects(c, {"short_recordings"});
  const auto frames = generateStaticDataset(model(), c);
  std::map<Group, std::vector<const HandFrame*>> groups;
  for (const auto& f : frames) groups[groupOf(f)].push_back(&f.frame);
  ASSERT_EQ(groups.size(), 2u * 19u * 5u * 3u);
  double total = 0.0;
  std::set<std::size_t> lengths;
  for (const auto& [key, g] : groups) {
    EXPECT_GE(g.size(), 3u);
    EXPECT_LE(g.size(), 20u);
    total += static_cast<double>(g.size());
    lengths.insert(g.size());
    EXPECT_EQ(static_cast<int>(g.size()), recordingFrames(c, std::get<0>(key), std::get<1>(key),
                                                          std::get<2>(key), std::get<3>(key)));
    // Each written frame stands for 10 device frames: about 1/12 s apart.
    for (std::size_t i = 1; i < g.size(); ++i)
      if (g[i]->valid && g[i - 1]->valid) {
        EXPECT_NEAR(g[i]->stamp - g[i - 1]->stamp, 10.0 / 120.0, 10.0 / 120.0);
        EXPECT_GE(g[i]->frame_id - g[i - 1]->frame_id, 1);
      }
  }
  const double mean = total / static_cast<double>(groups.size());
  EXPECT_NEAR(mean, 11.0, 1.0);
  EXPECT_GE(lengths.size(), 6u);  // a spread of lengths, not one

  // The time blocks keep a short recording's frames, its last one included: each averaged
  // frame is longer than a 0.08 s block, so it is a block of its own.
  PostureDatasetReport report;
  const PostureDataset d = buildPostureDataset(frames, {}, {}, &report);
  std::size_t valid = 0;
  for (const auto& f : frames) valid += validateFrame(f.frame) == FrameDefect::kNone;
  // (A recording with a single still frame has no interval to give it: dropped, rare.)
  EXPECT_LT(report.frames_incomplete_block, groups.size() / 20) << report.summary();
  EXPECT_GT(report.partial_blocks_kept, groups.size() / 2) << report.summary();
  EXPECT_GT(d.size(), valid * 8 / 10) << report.summary();
}

TEST(SimRealEffects, OccludedFingersAreGuessedFiniteAndWithTheirBoneLengths) {
  TrackingParams p;
  p.occlusion_guesses = true;
  SubjectParams subject = makeHumanSubject(3, 1, model().handLength());
  subject.side = HandSide::kRight;
  OcclusionGuesses guesses(model(), subject, p);
  const PostureSolver solver(model());
  const HandPose fist = solver.solve(postureSpec(Mode::kHri, "A"), subject);
  const HandJoints truth = model().forward(fist, subject.shape);
  Rng rng(5);
  const int frames = 120 * 60;
  std::size_t guessed = 0, moved = 0;
  std::array<int, kFingerCount> per_finger{};
  for (int n = 0; n < frames; ++n) {
    HandJoints j = truth;
    const int hidden = guesses.apply(j, fist, 0.0, rng);
    ASSERT_TRUE(finite(j)) << "frame " << n;
    int counted = 0;
    for (int f = 0; f < kFingerCount; ++f) {
      if (guesses.weight(f) <= 0.0) {
        EXPECT_EQ(j[f], truth[f]);  // a seen finger is reported where it is
        continue;
      }
      ++counted;
      ++per_finger[f];
      // All four bones still there, each as long as the finger's own.
      for (int b = 0; b + 1 < kJointCount; ++b)
        EXPECT_NEAR((j[f][b + 1] - j[f][b]).norm(), (truth[f][b + 1] - truth[f][b]).norm(), 1e-9);
      if ((j[f][kTip] - truth[f][kTip]).norm() > 0.005) ++moved;
    }
    EXPECT_EQ(hidden, counted);
    guessed += static_cast<std::size_t>(hidden);
  }
  const double share = static_cast<double>(guessed) / (kFingerCount * frames);
  // A curled fist: rate 0.08 x (0.3 + curl) per s, stretches of 0.3-1.5 s: about a tenth.
  EXPECT_GT(share, 0.03);
  EXPECT_LT(share, 0.25);
  EXPECT_GT(static_cast<double>(moved), 0.5 * static_cast<double>(guessed));  // degraded
  for (int f = 0; f < kFingerCount; ++f) EXPECT_GT(per_finger[f], 0) << "finger " << f;

  // Off (the default, and with tracking off): nothing is touched.
  OcclusionGuesses off(model(), subject, TrackingParams{});
  for (int n = 0; n < 1200; ++n) {
    HandJoints j = truth;
    EXPECT_EQ(off.apply(j, fist, 0.0, rng), 0);
  }
}

TEST(SimRealEffects, OcclusionGuessesOnlyMoveFingersAndKeepTheOtherStreams) {
  StaticDatasetConfig c;
  c.subjects = 2;
  c.labels = {"A", "5"};
  c.frames_per_position = 120;
  const auto plain = generateStaticDataset(model(), c);
  enableRealEffects(c, {"occlusion_guesses"});
  const auto guessed = generateStaticDataset(model(), c);
  ASSERT_EQ(plain.size(), guessed.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(plain[i].frame.valid, guessed[i].frame.valid);
    if (!plain[i].frame.valid) continue;
    EXPECT_EQ(plain[i].frame.palm_position, guessed[i].frame.palm_position);
    EXPECT_EQ(plain[i].frame.palm_normal, guessed[i].frame.palm_normal);
    EXPECT_EQ(validateFrame(guessed[i].frame), FrameDefect::kNone);  // plausible, finite
    for (int f = 0; f < kFingerCount; ++f)
      differ += plain[i].frame.fingers[f].tip_position != guessed[i].frame.fingers[f].tip_position;
  }
  EXPECT_GT(differ, 0u);
}

TEST(SimRealEffects, PostureHabitsAreStablePerSignerAndDifferBetweenSigners) {
  SubjectVariation v;
  v.posture_styles = true;
  const double ref = model().handLength();
  const SubjectParams a = makeHumanSubject(2, 1, ref, v);
  const SubjectParams a_again = makeHumanSubject(2, 1, ref, v);
  const SubjectParams b = makeHumanSubject(3, 1, ref, v);
  const SubjectParams a_plain = makeHumanSubject(2, 1, ref);
  // Switching the habits on leaves the rest of the signer as it was.
  EXPECT_EQ(a.shape.scale, a_plain.shape.scale);
  EXPECT_EQ(a.style.curl_gain, a_plain.style.curl_gain);
  EXPECT_EQ(a.placement.distance_m, a_plain.placement.distance_m);

  const PostureHabit ha = postureHabit(a.style, "C");
  const PostureHabit ha2 = postureHabit(a_again.style, "C");
  const PostureHabit hb = postureHabit(b.style, "C");
  const PostureHabit ha_l = postureHabit(a.style, "L");
  EXPECT_EQ(ha.closure, ha2.closure);
  EXPECT_EQ(ha.flex_rad, ha2.flex_rad);
  EXPECT_EQ(ha.thumb_rad, ha2.thumb_rad);
  EXPECT_NE(ha.closure, hb.closure);
  EXPECT_NE(ha.closure, ha_l.closure);
  EXPECT_LE(std::abs(ha.closure), 2.5 * v.posture_closure_sd);
  const PostureHabit none = postureHabit(a_plain.style, "C");
  EXPECT_EQ(none.closure, 0.0);
  EXPECT_EQ(none.thumb_reach_m, Vec3::Zero());

  // A signer's mean "C" is the same in every recording; two signers' differ more than their
  // size alone makes them differ.
  const PostureSolver solver(model());
  const PostureSpec& spec = postureSpec(Mode::kHri, "C");
  const HandPose pa = solver.solve(spec, a), pa2 = solver.solve(spec, a_again);
  EXPECT_EQ(pa.fingers, pa2.fingers);
  const HandPose plain = solver.solve(spec, a_plain);
  double change = 0.0;
  for (int f = 0; f < kFingerCount; ++f)
    for (int d = 0; d < kDofCount; ++d) change += std::abs(pa.fingers[f][d] - plain.fingers[f][d]);
  EXPECT_GT(change, 0.05);  // rad, summed over the 20 angles
  // Per recording, only the repeat spread varies around the signer's own version.
  Rng r1(1), r2(2);
  const HandPose rec1 = solver.solve(spec, a, &r1), rec2 = solver.solve(spec, a, &r2);
  for (int f = 1; f < kFingerCount; ++f)
    EXPECT_LT(std::abs(rec1.fingers[f][kBase] - rec2.fingers[f][kBase]),
              8.0 * a.style.repeat_sd_rad);
}

TEST(SimRealEffects, ScaleMultipliesTheStrengthsButNotTheLengths) {
  StaticDatasetConfig c;
  enableRealEffects(c, {"all"});
  scaleRealEffects(c, 2.0);
  EXPECT_DOUBLE_EQ(c.tracking.flip_rate_hz, 2.0 * TrackingParams{}.flip_rate_hz);
  EXPECT_DOUBLE_EQ(c.tracking.occlusion_guess_rate_hz,
                   2.0 * TrackingParams{}.occlusion_guess_rate_hz);
  EXPECT_DOUBLE_EQ(c.variation.posture_closure_sd, 2.0 * SubjectVariation{}.posture_closure_sd);
  EXPECT_DOUBLE_EQ(c.variation.orientation_offset_sd_rad,
                   2.0 * SubjectVariation{}.orientation_offset_sd_rad);
  EXPECT_DOUBLE_EQ(c.variation.palm_away_signer_probability,
                   2.0 * SubjectVariation{}.palm_away_signer_probability);
  // A kind, not a strength: the palm-away roll stays.
  EXPECT_DOUBLE_EQ(c.variation.palm_away_roll_min_rad, SubjectVariation{}.palm_away_roll_min_rad);
  EXPECT_DOUBLE_EQ(c.short_recordings.mean_frames, ShortRecordings{}.mean_frames);
  bool scaled_line = false;
  for (const auto& line : describeDataset(c))
    scaled_line |= line.find("scaled") != std::string::npos;
  EXPECT_TRUE(scaled_line);
  EXPECT_THROW(scaleRealEffects(c, -1.0), std::invalid_argument);
  EXPECT_THROW(scaleRealEffects(c, std::nan("")), std::invalid_argument);
}

TEST(SimRealEffects, SessionsCarryFlipsAndHabitsToo) {
  SessionConfig c;
  c.sequence = {"0", "C", "L", "5"};
  c.tracking.hand_type_flips = true;
  c.variation.posture_styles = true;
  SessionSimulator sim(model(), c);
  ASSERT_GT(sim.subject().style.posture_style_seed, 0u);
  std::size_t valid = 0, flipped = 0;
  while (!sim.finished()) {
    const HandFrame f = sim.next();
    if (!f.valid) continue;
    ++valid;
    flipped += f.side != sim.subject().side;
  }
  EXPECT_GT(flipped, 0u);
  EXPECT_LT(flipped, valid / 5);
}

TEST(SimRealEffects, ShortRecordingsBadConfigurationIsRefused) {
  StaticDatasetConfig c;
  c.subjects = 1;
  enableRealEffects(c, {"short_recordings"});
  c.short_recordings.min_frames = 5;
  c.short_recordings.max_frames = 4;
  EXPECT_THROW(generateStaticDataset(model(), c), std::invalid_argument);
}
