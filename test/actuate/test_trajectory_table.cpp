// Building gesture trajectories from the node's param-like map: pose labels resolved through
// the pose table, explicit targets, and every validation error reported with gesture and
// keyframe (clamping also names the joint).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/actuate/trajectory_table.h"

using namespace sign_hand::actuate;

namespace {

struct LogCapture {
  std::vector<std::pair<LogLevel, std::string>> lines;
  LogFn fn() {
    return [this](LogLevel level, const std::string& m) { lines.emplace_back(level, m); };
  }
  bool contains(LogLevel level, const std::string& text) const {
    for (const auto& [l, m] : lines)
      if (l == level && m.find(text) != std::string::npos) return true;
    return false;
  }
};

PoseTable handPoses() {
  PoseTable poses(JointGroup::kHand);
  poses.load({{"5", {1, 1, 1, 1, 1}}, {"A", {0, 0, 0, 0, 0}}, {"1", {0, 1, 0, 0, 0}}}, {});
  return poses;
}

PoseTable wristPoses() {
  PoseTable poses(JointGroup::kWrist);
  poses.load({{"5", {0.5}}}, {});
  return poses;
}

}  // namespace

TEST(TrajectoryTable, BuildsFromPoseLabelsAndExplicitTargets) {
  TrajectorySpecs specs;
  specs["grab"] = {{0.0, "5", {}}, {0.9, "A", {}}, {2.4, "5", {}}};
  specs["love"] = {{0.0, "", {1, 1, 0, 0, 1}}, {2.8, "", {1, 1, 0, 0, 1}}};
  TrajectoryTable table(JointGroup::kHand);
  LogCapture log;
  EXPECT_EQ(table.load(specs, handPoses(), log.fn()), 2u);
  EXPECT_TRUE(log.lines.empty());
  EXPECT_EQ(table.gestures(), (std::vector<std::string>{"grab", "love"}));
  const Trajectory* grab = table.find("grab");
  ASSERT_NE(grab, nullptr);
  ASSERT_EQ(grab->keyframes.size(), 3u);
  EXPECT_EQ(grab->keyframes[1].targets, (std::vector<double>{0, 0, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(grab->duration(), 2.4);
  EXPECT_EQ(table.find("love")->keyframes[0].targets, (std::vector<double>{1, 1, 0, 0, 1}));
  EXPECT_EQ(table.find("wave"), nullptr);
}

TEST(TrajectoryTable, WristPathWithOneTargetPerKeyframe) {
  TrajectorySpecs specs;
  specs["no"] = {{0.0, "", {0.5}}, {0.7, "", {0.0}}, {2.1, "", {1.0}}, {2.8, "5", {}}};
  TrajectoryTable table(JointGroup::kWrist);
  ASSERT_EQ(table.load(specs, wristPoses(), {}), 1u);
  const Trajectory* no = table.find("no");
  ASSERT_NE(no, nullptr);
  EXPECT_EQ(no->sample(0.7), std::vector<double>{0.0});
  EXPECT_EQ(no->sample(2.1), std::vector<double>{1.0});
  EXPECT_EQ(no->sample(2.8), std::vector<double>{0.5});
}

TEST(TrajectoryTable, OutOfRangeTargetsAreClampedNamingGestureKeyframeAndJoint) {
  TrajectorySpecs specs;
  specs["click"] = {{0.0, "5", {}}, {0.8, "", {1.0, -0.2, 1.0, 1.0, 1.3}}};
  TrajectoryTable table(JointGroup::kHand);
  LogCapture log;
  ASSERT_EQ(table.load(specs, handPoses(), log.fn()), 1u);
  EXPECT_EQ(table.find("click")->keyframes[1].targets, (std::vector<double>{1, 0, 1, 1, 1}));
  EXPECT_TRUE(log.contains(LogLevel::kWarn, "'click' (hand) keyframe 1: index = -0.2"));
  EXPECT_TRUE(log.contains(LogLevel::kWarn, "'click' (hand) keyframe 1: pinky = 1.3"));
}

TEST(TrajectoryTable, InvalidGesturesAreDroppedWithAnErrorNamingThem) {
  TrajectorySpecs specs;
  specs["empty"] = {};
  specs["late_start"] = {{0.5, "5", {}}, {1.0, "A", {}}};
  specs["backwards"] = {{0.0, "5", {}}, {1.0, "A", {}}, {1.0, "5", {}}};
  specs["unknown_pose"] = {{0.0, "5", {}}, {1.0, "Z", {}}};
  specs["short"] = {{0.0, "5", {}}, {1.0, "", {0.5, 0.5}}};
  specs["both"] = {{0.0, "5", {1, 1, 1, 1, 1}}};
  specs["nan_time"] = {{0.0, "5", {}}, {std::nan(""), "A", {}}};
  specs["grab"] = {{0.0, "5", {}}, {1.0, "A", {}}};
  TrajectoryTable table(JointGroup::kHand);
  LogCapture log;
  EXPECT_EQ(table.load(specs, handPoses(), log.fn()), 1u);
  EXPECT_EQ(table.gestures(), std::vector<std::string>{"grab"});
  EXPECT_TRUE(log.contains(LogLevel::kError, "'empty' (hand) has no keyframes"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "'late_start' (hand) keyframe 0: the first"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "'backwards' (hand) keyframe 2: time 1.0"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "'unknown_pose' (hand) keyframe 1: unknown pose 'Z'"));
  EXPECT_TRUE(
      log.contains(LogLevel::kError, "'short' (hand) keyframe 1: 2 targets, the hand needs 5"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "'both' (hand) keyframe 0: give either"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "'nan_time' (hand) keyframe 1: time must be"));
}

TEST(TrajectoryTable, RefusesThePoseTableOfTheOtherJointGroup) {
  TrajectorySpecs specs;
  specs["grab"] = {{0.0, "5", {}}, {1.0, "5", {}}};
  TrajectoryTable table(JointGroup::kHand);
  LogCapture log;
  EXPECT_EQ(table.load(specs, wristPoses(), log.fn()), 0u);
  EXPECT_EQ(table.find("grab"), nullptr);
  EXPECT_TRUE(log.contains(LogLevel::kError, "hand trajectory table was given the wrist pose"));
}
