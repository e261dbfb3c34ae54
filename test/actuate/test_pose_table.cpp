// Pose table: the thesis' example, clamping with a warning, wrong sizes, unknown labels; and
// the channel's use of it (rejected predictions, manual targets).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "sign_hand/actuate/motor_channel.h"
#include "sign_hand/actuate/pose_file.h"
#include "sign_hand/actuate/pose_table.h"

using namespace sign_hand::actuate;

namespace {

struct LogCapture {
  std::vector<std::pair<LogLevel, std::string>> lines;
  LogFn fn() {
    return
        [this](LogLevel level, const std::string& message) { lines.emplace_back(level, message); };
  }
  bool contains(LogLevel level, const std::string& text) const {
    for (const auto& [l, m] : lines)
      if (l == level && m.find(text) != std::string::npos) return true;
    return false;
  }
};

}  // namespace

TEST(PoseTable, ThesisDigitOneExample) {
  // Thesis 3.2: class 1 -> fingers [0, 1, 0, 0, 0], wrist 0.5.
  PoseTable hand(JointGroup::kHand);
  PoseTable wrist(JointGroup::kWrist);
  LogCapture log;
  EXPECT_EQ(hand.load({{"1", {0, 1, 0, 0, 0}}}, log.fn()), 1u);
  EXPECT_EQ(wrist.load({{"1", {0.5}}}, log.fn()), 1u);
  EXPECT_TRUE(log.lines.empty());
  ASSERT_TRUE(hand.lookup("1"));
  EXPECT_EQ(*hand.lookup("1"), (std::vector<double>{0, 1, 0, 0, 0}));
  ASSERT_TRUE(wrist.lookup("1"));
  EXPECT_DOUBLE_EQ((*wrist.lookup("1"))[0], 0.5);
}

TEST(PoseTable, OutOfRangeValuesAreClampedWithAWarningNamingLabelAndJoint) {
  PoseTable hand(JointGroup::kHand);
  LogCapture log;
  hand.load({{"Y", {1.2, 0, 0, 0, -0.1}}}, log.fn());
  EXPECT_EQ(*hand.lookup("Y"), (std::vector<double>{1, 0, 0, 0, 0}));
  EXPECT_TRUE(log.contains(LogLevel::kWarn, "'Y': thumb = 1.2"));
  EXPECT_TRUE(log.contains(LogLevel::kWarn, "'Y': pinky = -0.1"));
}

TEST(PoseTable, WrongNumberOfValuesIsSkipped) {
  PoseTable wrist(JointGroup::kWrist);
  LogCapture log;
  EXPECT_EQ(wrist.load({{"C", {1.0}}, {"X", {0.0, 0.5}}}, log.fn()), 1u);
  EXPECT_FALSE(wrist.lookup("X"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "pose 'X' has 2 values, the wrist needs 1"));
}

TEST(PoseTable, UnknownLabelsAreCounted) {
  PoseTable hand(JointGroup::kHand);
  hand.load({{"5", {1, 1, 1, 1, 1}}}, {});
  EXPECT_FALSE(hand.lookup("grab"));
  EXPECT_FALSE(hand.lookup(""));
  EXPECT_TRUE(hand.lookup("5"));
  EXPECT_EQ(hand.misses(), 2u);
  EXPECT_EQ(hand.labels(), std::vector<std::string>{"5"});
}

TEST(PoseTable, ClampTargetsClampsFiniteValuesOnlyAndNanIsNeverAnEndStop) {
  std::vector<double> v{std::nan(""), 0.25, 3.0};
  EXPECT_TRUE(clampTargets(v));
  EXPECT_TRUE(std::isnan(v[0]));  // left for allFinite's callers to refuse, not made 0
  EXPECT_EQ(v[1], 0.25);
  EXPECT_EQ(v[2], 1.0);
  EXPECT_FALSE(allFinite(v));
  std::vector<double> fine{0.0, 1.0};
  EXPECT_FALSE(clampTargets(fine));
  EXPECT_TRUE(allFinite(fine));
  EXPECT_FALSE(allFinite({0.5, std::numeric_limits<double>::infinity()}));
}

TEST(PoseTable, NonFinitePoseIsRefusedNamingLabelAndJoint) {
  PoseTable hand(JointGroup::kHand);
  LogCapture log;
  EXPECT_EQ(hand.load({{"5", {1, 1, 1, 1, 1}}, {"B", {0, 1, std::nan(""), 1, 1}}}, log.fn()), 1u);
  EXPECT_FALSE(hand.lookup("B"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "pose 'B': middle = nan is not a finite number"))
      << log.lines.size();
}

TEST(MotorChannel, NonFiniteOrAbsurdTargetsNeverBecomeACommand) {
  MotorNodeConfig config = MotorNodeConfig::defaults(JointGroup::kWrist);
  config.port = "/nonexistent/sign_hand_wrist";
  config.link.reconnect_period = 0.05;
  PoseTable poses(JointGroup::kWrist);
  poses.load({{"1", {0.5}}}, {});
  LogCapture log;
  std::mutex log_mutex;
  LogFn locked = [&](LogLevel l, const std::string& m) {
    std::lock_guard<std::mutex> lock(log_mutex);
    log.lines.emplace_back(l, m);
  };
  MotorChannel channel(config, poses, nullptr, {}, locked);
  channel.start();
  PredictionInput p;
  p.kind = PredictionKind::kManual;
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    p.targets = {bad};
    channel.handlePrediction(p);
  }
  p.targets = {1e30};  // finite: clamped, as before
  channel.handlePrediction(p);
  channel.stop();
  const ChannelStats s = channel.stats();
  EXPECT_EQ(s.non_finite, 3u);
  EXPECT_EQ(s.manual, 1u);
  EXPECT_EQ(s.clamped, 1u);
  EXPECT_EQ(channel.linkStats().submitted, 1u);  // only the clamped finite one
  std::lock_guard<std::mutex> lock(log_mutex);
  EXPECT_TRUE(log.contains(LogLevel::kError, "non-finite targets [nan] ignored"));
}

TEST(MotorChannel, RoutesPredictionsThroughThePoseTableOrManualTargets) {
  // The port is a path that does not exist: the channel must still count and route (the link
  // just keeps retrying to open it), and nothing may block.
  MotorNodeConfig config = MotorNodeConfig::defaults(JointGroup::kHand);
  config.port = "/nonexistent/sign_hand_hand";
  config.link.reconnect_period = 0.05;
  PoseTable poses(JointGroup::kHand);
  poses.load({{"1", {0, 1, 0, 0, 0}}}, {});
  LogCapture log;
  std::mutex log_mutex;
  LogFn locked = [&](LogLevel l, const std::string& m) {
    std::lock_guard<std::mutex> lock(log_mutex);
    log.lines.emplace_back(l, m);
  };
  MotorChannel channel(config, poses, nullptr, {}, locked);
  channel.start();

  PredictionInput p;
  p.label = "1";
  channel.handlePrediction(p);  // from the table
  p.rejected = true;
  channel.handlePrediction(p);  // skipped
  p.rejected = false;
  p.label = "Q";
  channel.handlePrediction(p);  // unknown label
  p.label = "";
  p.targets = {0.2, 0.2, 0.2, 0.2, 1.5};
  channel.handlePrediction(p);  // manual, clamped
  p.targets = {0.5};
  channel.handlePrediction(p);  // manual, wrong count
  // Let the link try (and fail) to open the port at least once; the deadline is generous.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (channel.linkStats().open_failures == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  channel.stop();

  const ChannelStats s = channel.stats();
  EXPECT_EQ(s.predictions, 5u);
  EXPECT_EQ(s.from_pose, 1u);
  EXPECT_EQ(s.rejected, 1u);
  EXPECT_EQ(s.unknown_label, 1u);
  EXPECT_EQ(s.manual, 1u);
  EXPECT_EQ(s.clamped, 1u);
  EXPECT_EQ(s.bad_target_count, 1u);
  // Two commands reached the link; nothing was connected to send them to.
  EXPECT_EQ(channel.linkStats().submitted, 2u);
  EXPECT_EQ(channel.linkStats().frames_written, 0u);
  std::lock_guard<std::mutex> lock(log_mutex);
  EXPECT_TRUE(log.contains(LogLevel::kWarn, "label 'Q'"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "1 targets ignored: the hand needs 5"));
  EXPECT_TRUE(log.contains(LogLevel::kError, "/nonexistent/sign_hand_hand"));
  EXPECT_NE(channel.summary().find("unknown label 1"), std::string::npos) << channel.summary();
}

TEST(MotorNodeConfig, DefaultsAndSanitize) {
  MotorNodeConfig hand = MotorNodeConfig::defaults(JointGroup::kHand);
  MotorNodeConfig wrist = MotorNodeConfig::defaults(JointGroup::kWrist);
  EXPECT_EQ(hand.port, "/dev/ttyACM0");
  EXPECT_EQ(wrist.port, "/dev/ttyACM1");
  EXPECT_EQ(hand.baud_rate, 115200);
  EXPECT_EQ(predictionTopic(JointGroup::kHand), "position_hand");  // relative: namespaces
  EXPECT_EQ(enableTopic(JointGroup::kWrist), "enable_motors_wrist");
  EXPECT_TRUE(hand.sanitize().empty());
  hand.link.ack_timeout = -1.0;
  hand.link.retries = -2;
  hand.port.clear();
  EXPECT_EQ(hand.sanitize().size(), 3u);
  EXPECT_GT(hand.link.ack_timeout, 0.0);
  EXPECT_EQ(hand.link.retries, 0);
  EXPECT_EQ(hand.port, "/dev/ttyACM0");
  // Every parameter is bound exactly once.
  std::set<std::string> names;
  for (const auto& p : hand.params()) EXPECT_TRUE(names.insert(p.name).second) << p.name;
  EXPECT_EQ(names.count("port"), 1u);
  EXPECT_EQ(names.count("enabled_on_start"), 1u);
}

// The shipped configuration files: the pose table through the nodes' reader (pose_file.h).
namespace {

std::string sourcePath(const std::string& relative) {
  return std::string(SIGN_HAND_SOURCE_DIR) + "/" + relative;
}

// Top-level "key: value" lines.
std::set<std::string> topLevelKeys(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::set<std::string> keys;
  const std::regex key(R"(^([a-z_]+):)");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, key)) keys.insert(m[1]);
  return keys;
}

}  // namespace

TEST(ConfigFiles, EveryNodeParameterIsInBothNodeFilesAndNothingElse) {
  MotorNodeConfig config = MotorNodeConfig::defaults(JointGroup::kHand);
  std::set<std::string> names;
  for (const auto& p : config.params()) names.insert(p.name);
  EXPECT_EQ(topLevelKeys(sourcePath("config/hand_motor.yaml")), names);
  EXPECT_EQ(topLevelKeys(sourcePath("config/wrist_motor.yaml")), names);
}

TEST(ConfigFiles, PoseFileCoversEveryPostureWithValidValues) {
  const std::string path = sourcePath("config/poses.yaml");
  LogCapture log;
  PoseTable hand(JointGroup::kHand);
  PoseTable wrist(JointGroup::kWrist);
  const PoseFile file = readPoseFile(path);
  hand.load(file.hand, log.fn());
  wrist.load(file.wrist, log.fn());
  EXPECT_TRUE(log.lines.empty()) << log.lines.front().second;
  // HRI: digits 0-9 and A B C F I L U X Y; RRI (0-9 A C I L X Y) is a subset.
  const std::vector<std::string> hri = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9",
                                        "A", "B", "C", "F", "I", "L", "U", "X", "Y"};
  EXPECT_EQ(hand.labels().size(), hri.size());
  EXPECT_EQ(wrist.labels().size(), hri.size());
  for (const std::string& label : hri) {
    ASSERT_TRUE(hand.lookup(label)) << label;
    ASSERT_TRUE(wrist.lookup(label)) << label;
  }
  // Thesis 3.2: "1" -> [0, 1, 0, 0, 0], wrist 0.5.
  EXPECT_EQ(*hand.lookup("1"), (std::vector<double>{0, 1, 0, 0, 0}));
  EXPECT_EQ(*hand.lookup("5"), std::vector<double>(5, 1.0));
  EXPECT_EQ(*hand.lookup("A"), std::vector<double>(5, 0.0));
  // Thesis 4.1: C at +45 deg, X at -45 deg, the digit 0 at the +45 deg limit; the rest face
  // the observer.
  for (const std::string& label : hri) {
    const double expected = label == "C" || label == "0" ? 1.0 : label == "X" ? 0.0 : 0.5;
    EXPECT_DOUBLE_EQ((*wrist.lookup(label))[0], expected) << label;
  }
}

TEST(MotorChannel, NarrowsCommandsIntoTheRobotsJointLimits) {
  MotorNodeConfig config = MotorNodeConfig::defaults(JointGroup::kWrist);
  config.port = "/nonexistent/sign_hand_wrist";
  PoseTable poses(JointGroup::kWrist);
  poses.load({{"C", {1.0}}, {"1", {0.5}}}, {});
  MotorChannel channel(config, poses, nullptr, {}, {});
  EXPECT_FALSE(channel.setCommandRanges({{0.0, 0.9}, {0.0, 1.0}}));  // the wrist has one joint
  EXPECT_FALSE(channel.setCommandRanges({{0.6, 0.4}}));
  EXPECT_FALSE(channel.setCommandRanges({{-0.1, 0.9}}));
  ASSERT_TRUE(channel.setCommandRanges({{0.2, 0.9}}));  // e.g. soft limits at -27..+36 deg
  PredictionInput p;
  p.label = "C";
  channel.handlePrediction(p);  // 1.0 -> 0.9
  p.label = "1";
  channel.handlePrediction(p);  // 0.5 stays
  EXPECT_EQ(channel.stats().joint_limited, 1u);
  EXPECT_EQ(channel.linkStats().submitted, 2u);
  EXPECT_NE(channel.summary().find("narrowed into the joint limits 1"), std::string::npos);
}
