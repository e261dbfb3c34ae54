// config/trajectories.yaml through the motor nodes' reader (actuate/trajectory_file.h, yaml-cpp),
// and on into the TrajectoryTable with the bundled pose table.
#include <gtest/gtest.h>

#include <string>

#include "sign_hand/actuate/pose_file.h"
#include "sign_hand/actuate/trajectory_file.h"

using namespace sign_hand::actuate;

namespace {

std::string why(const std::string& text) {
  try {
    parseTrajectoryFile(text, "t.yaml");
  } catch (const TableFileError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(TrajectoryFile, TheBundledFileBuildsEveryGestureForBothGroups) {
  const std::string dir = std::string(SIGN_HAND_SOURCE_DIR) + "/config/";
  const PoseFile poses = readPoseFile(dir + "poses.yaml");
  const TrajectoryFile file = readTrajectoryFile(dir + "trajectories.yaml");
  EXPECT_EQ(file.gestures.size(), 10u);  // the ten gestures of thesis 5.1
  for (JointGroup g : {JointGroup::kHand, JointGroup::kWrist}) {
    PoseTable table(g);
    table.load(poses.group(g), {});
    std::vector<std::string> errors;
    TrajectoryTable trajectories(g);
    EXPECT_EQ(trajectories.load(file.group(g), table,
                                [&](LogLevel, const std::string& m) { errors.push_back(m); }),
              10u);
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
  ASSERT_EQ(file.hand.count("grab"), 1u);
  const std::vector<KeyframeSpec>& grab = file.hand.at("grab");
  ASSERT_EQ(grab.size(), 4u);
  EXPECT_EQ(grab[1].time, 0.9);
  EXPECT_EQ(grab[1].pose, "A");
}

TEST(TrajectoryFile, ShapesAndBareNames) {
  const TrajectoryFile f = parseTrajectoryFile(
      "no:\n  wrist:\n    - {time: 0, targets: 0.5}\n    - {time: 0.7, targets: [0]}\n"
      "grab:\n  hand:\n    - time: 0\n      pose: 5\n",
      "t.yaml");
  EXPECT_EQ(f.gestures, (std::vector<std::string>{"no", "grab"}));  // `no:` is the name "no"
  ASSERT_EQ(f.wrist.count("no"), 1u);
  EXPECT_EQ(f.wrist.at("no")[1].targets, (std::vector<double>{0.0}));
  EXPECT_EQ(f.hand.count("no"), 0u);
  EXPECT_EQ(f.hand.at("grab")[0].pose, "5");  // an unquoted label is its text
  EXPECT_EQ(why(""), "accepted");
}

TEST(TrajectoryFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(why("g:\n  hand:\n    - {time: .nan, pose: \"5\"}\n"),
            "t.yaml:3:14: gesture 'g' hand keyframe 0 time: .nan is not finite");
  EXPECT_EQ(why("g:\n  hand:\n    - {time: -1, pose: \"5\"}\n"),
            "t.yaml:3:14: gesture 'g' hand keyframe 0 time: must be >= 0");
  EXPECT_EQ(why("g:\n  wrist:\n    - {time: 0, targets: 1.2}\n"),
            "t.yaml:3:26: gesture 'g' wrist keyframe 0 targets: 1.2 is outside [0,1]");
  EXPECT_EQ(why("g:\n  wrist:\n    - {time: 0, targets: [x]}\n"),
            "t.yaml:3:27: gesture 'g' wrist keyframe 0 targets: 'x' is not a number");
  EXPECT_EQ(why("g:\n  wrist:\n    - {time: 0, pose: \"5\", targets: 0.5}\n"),
            "t.yaml:3:7: gesture 'g' wrist keyframe 0: give either a pose or targets");
  EXPECT_EQ(why("g:\n  wrist:\n    - {pose: \"5\"}\n"),
            "t.yaml:3:7: gesture 'g' wrist keyframe 0: no time");
  EXPECT_EQ(why("g:\n  wrist:\n    - {time: 0, pose: \"5\", speed: 2}\n"),
            "t.yaml:3:28: gesture 'g' wrist keyframe 0: unknown key 'speed' (expected time, pose, "
            "targets)");
  EXPECT_EQ(why("g:\n  arm: []\n"),
            "t.yaml:2:3: gesture 'g': unknown key 'arm' (expected hand or wrist)");
  EXPECT_EQ(why("g:\n  hand: {time: 0}\n"),
            "t.yaml:2:9: gesture 'g' hand: expected a list of keyframes");
  EXPECT_EQ(why("g:\n  hand: []\n"), "t.yaml:2:9: gesture 'g' hand: expected a list of keyframes");
  EXPECT_EQ(why("g: 1\n"), "t.yaml:1:4: gesture 'g': expected a map of hand: and/or wrist:");
  EXPECT_EQ(
      why("g:\n  hand: [{time: 0, pose: \"5\"}]\n\"g\":\n  wrist: [{time: 0, pose: \"5\"}]\n"),
      "t.yaml:3:1: gesture 'g' given twice");
  try {
    readTrajectoryFile("/nonexistent/trajectories.yaml");
    FAIL();
  } catch (const TableFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/trajectories.yaml: cannot open: does not exist");
  }
}
