// Fixed-rate playback with an injected clock: the sample count for a known duration, ending
// exactly on the last keyframe, late ticks skipping rather than replaying, clean interruption;
// and MotorChannel's routing of dynamic labels (trajectory, pose fallback, unknown).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sign_hand/actuate/motor_channel.h"
#include "sign_hand/actuate/trajectory_player.h"

using namespace sign_hand::actuate;

namespace {

Trajectory grab() {
  Trajectory t;
  t.keyframes = {{0.0, {1, 1, 1, 1, 1}}, {1.0, {0, 0, 0, 0, 0}}, {2.0, {1, 1, 1, 1, 1}}};
  return t;
}

struct Recorder {
  std::vector<TargetCommand> commands;
  TrajectoryPlayer::SubmitFn fn() {
    return [this](TargetCommand c) { commands.push_back(std::move(c)); };
  }
};

}  // namespace

TEST(TrajectoryPlayer, SamplesAtAFixedRateAndEndsOnTheLastKeyframe) {
  Recorder out;
  TrajectoryPlayer player(50.0, out.fn());
  player.start(grab(), CommandSource{"grab", 12.5, 7}, 100.0);
  ASSERT_EQ(out.commands.size(), 1u);  // the first sample goes out at once
  // One tick per period, exactly on time: 2 s at 50 Hz is samples 0 .. 100.
  int ticks = 0;
  while (player.tick(100.0 + (++ticks) / 50.0)) {
  }
  EXPECT_EQ(ticks, 100);
  ASSERT_EQ(out.commands.size(), 101u);
  EXPECT_EQ(out.commands.front().targets, (std::vector<double>{1, 1, 1, 1, 1}));
  EXPECT_EQ(out.commands[50].targets, (std::vector<double>{0, 0, 0, 0, 0}));  // t = 1.0 s
  EXPECT_EQ(out.commands.back().targets, (std::vector<double>{1, 1, 1, 1, 1}));
  for (const TargetCommand& c : out.commands) {
    EXPECT_EQ(c.source.label, "grab");
    EXPECT_EQ(c.source.frame_id, 7);
    EXPECT_DOUBLE_EQ(c.source.stamp, 12.5);
  }
  EXPECT_FALSE(player.playing());
  EXPECT_FALSE(player.tick(200.0));  // finished: nothing more
  EXPECT_EQ(out.commands.size(), 101u);
  EXPECT_EQ(player.stats().started, 1u);
  EXPECT_EQ(player.stats().completed, 1u);
  EXPECT_EQ(player.stats().samples, 101u);
  EXPECT_EQ(player.stats().skipped, 0u);
}

TEST(TrajectoryPlayer, DurationThatIsNotAWholeNumberOfPeriodsEndsExactly) {
  Trajectory t;
  t.keyframes = {{0.0, {0.5}}, {0.105, {1.0}}};  // 5.25 periods at 50 Hz
  Recorder out;
  TrajectoryPlayer player(50.0, out.fn());
  player.start(t, {}, 0.0);
  for (int i = 1; i <= 10; ++i) player.tick(i / 50.0);
  ASSERT_EQ(out.commands.size(), 7u);  // samples at 0, .02, ... .10 and the end at .105
  EXPECT_EQ(out.commands.back().targets, std::vector<double>{1.0});
  EXPECT_LT(out.commands[5].targets[0], 1.0);
}

TEST(TrajectoryPlayer, LateTicksSkipSamplesInsteadOfReplayingThem) {
  Recorder out;
  TrajectoryPlayer player(50.0, out.fn());
  player.start(grab(), {}, 0.0);
  player.tick(0.0);  // the same instant again: nothing new is due
  EXPECT_EQ(out.commands.size(), 1u);
  player.tick(0.5);  // a stall of 25 periods: sample 25 goes out, 1..24 are skipped
  ASSERT_EQ(out.commands.size(), 2u);
  EXPECT_EQ(out.commands[1].targets, grab().sample(0.5));
  EXPECT_EQ(player.stats().skipped, 24u);
  player.tick(9.0);  // far past the end: the last keyframe, then done
  EXPECT_EQ(out.commands.back().targets, (std::vector<double>{1, 1, 1, 1, 1}));
  EXPECT_FALSE(player.playing());
  EXPECT_EQ(player.stats().completed, 1u);
}

TEST(TrajectoryPlayer, InterruptionStopsTheOldTrajectoryForGood) {
  Recorder out;
  TrajectoryPlayer player(50.0, out.fn());
  player.start(grab(), CommandSource{"grab", 0, 1}, 0.0);
  for (int i = 1; i <= 20; ++i) player.tick(i / 50.0);
  // What MotorChannel does for a new static label: interrupt, then submit its command.
  EXPECT_TRUE(player.interrupt());
  TargetCommand one;
  one.targets = {0, 1, 0, 0, 0};
  one.source.label = "1";
  out.fn()(one);
  for (int i = 21; i <= 200; ++i) EXPECT_FALSE(player.tick(i / 50.0));
  EXPECT_EQ(out.commands.back().source.label, "1");
  EXPECT_EQ(out.commands.size(), 22u);
  EXPECT_FALSE(player.interrupt());  // nothing left to interrupt
  EXPECT_EQ(player.stats().interrupted, 1u);
  EXPECT_EQ(player.stats().completed, 0u);

  // Another gesture replaces a running one: counted as interrupted, and from then on only the
  // new gesture's samples go out.
  player.start(grab(), CommandSource{"grab", 0, 2}, 10.0);
  player.tick(10.2);
  player.start(grab(), CommandSource{"one", 0, 3}, 10.3);
  const std::size_t switched = out.commands.size() - 1;
  for (int i = 1; i <= 150; ++i) player.tick(10.3 + i / 50.0);
  for (std::size_t i = switched; i < out.commands.size(); ++i)
    EXPECT_EQ(out.commands[i].source.label, "one") << i;
  EXPECT_EQ(player.stats().interrupted, 2u);
  EXPECT_EQ(player.stats().completed, 1u);
}

TEST(MotorChannel, DynamicLabelsPlayATrajectoryFallBackToAPoseOrAreCounted) {
  // No board (the port does not exist): the link counts what was submitted to it.
  MotorNodeConfig config = MotorNodeConfig::defaults(JointGroup::kHand);
  config.port = "/nonexistent/sign_hand_trajectory_hand";
  config.trajectory_rate = 10.0;
  PoseTable poses(JointGroup::kHand);
  poses.load({{"5", {1, 1, 1, 1, 1}},
              {"A", {0, 0, 0, 0, 0}},
              {"1", {0, 1, 0, 0, 0}},
              {"L", {1, 1, 0, 0, 0}}},
             {});
  TrajectoryTable trajectories(JointGroup::kHand);
  trajectories.load({{"grab", {{0.0, "5", {}}, {1.0, "A", {}}, {2.0, "5", {}}}}}, poses, {});
  std::vector<std::string> warnings;
  MotorChannel channel(config, poses, nullptr, {}, [&](LogLevel level, const std::string& m) {
    if (level == LogLevel::kWarn) warnings.push_back(m);
  });
  double now = 0.0;
  channel.setTrajectories(trajectories, [&now] { return now; });

  PredictionInput p;
  p.kind = PredictionKind::kDynamic;
  p.label = "grab";
  channel.handlePrediction(p);  // sample 0
  for (int i = 1; i <= 5; ++i) {
    now = i * 0.1;
    EXPECT_TRUE(channel.tick());  // samples 1..5
  }
  p.kind = PredictionKind::kStatic;
  p.label = "L";  // the posture, not the gesture of the same name: interrupts
  channel.handlePrediction(p);
  now = 5.0;
  EXPECT_FALSE(channel.tick());
  p.kind = PredictionKind::kDynamic;
  p.label = "L";  // no trajectory here: its pose
  channel.handlePrediction(p);
  p.label = "wave";  // neither
  channel.handlePrediction(p);
  p.label = "grab";
  p.rejected = true;  // rejected gestures start nothing
  channel.handlePrediction(p);
  p.rejected = false;
  channel.handlePrediction(p);  // plays; disabling the motors stops it
  channel.setEnabled(false);
  now = 6.0;
  EXPECT_FALSE(channel.tick());

  const ChannelStats s = channel.stats();
  EXPECT_EQ(s.predictions, 6u);
  EXPECT_EQ(s.trajectories.started, 2u);
  EXPECT_EQ(s.trajectories.interrupted, 2u);
  EXPECT_EQ(s.trajectories.completed, 0u);
  EXPECT_EQ(s.trajectories.samples, 7u);
  EXPECT_EQ(s.gesture_as_pose, 1u);
  EXPECT_EQ(s.unknown_gesture, 1u);
  EXPECT_EQ(s.rejected, 1u);
  EXPECT_EQ(s.from_pose, 2u);
  // 7 samples, the static "L" and the dynamic "L" as a pose.
  EXPECT_EQ(channel.linkStats().submitted, 9u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("gesture 'wave'"), std::string::npos) << warnings[0];
  EXPECT_NE(channel.summary().find("trajectories 2 (completed 0, interrupted 2"), std::string::npos)
      << channel.summary();
}
