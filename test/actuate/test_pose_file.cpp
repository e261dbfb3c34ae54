// config/poses.yaml through the one reader the motor nodes and the simulator share
// (actuate/pose_file.h, yaml-cpp).
#include <gtest/gtest.h>

#include <string>

#include "sign_hand/actuate/pose_file.h"

using namespace sign_hand::actuate;

namespace {

std::string why(const std::string& text) {
  try {
    parsePoseFile(text, "p.yaml");
  } catch (const TableFileError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(PoseFile, ReadsTheBundledTable) {
  const PoseFile f = readPoseFile(std::string(SIGN_HAND_SOURCE_DIR) + "/config/poses.yaml");
  ASSERT_EQ(f.hand.count("1"), 1u);
  EXPECT_EQ(f.hand.at("1"), (std::vector<double>{0.0, 1.0, 0.0, 0.0, 0.0}));  // thesis 3.2
  EXPECT_EQ(f.wrist.at("C"), (std::vector<double>{1.0}));
  EXPECT_EQ(f.wrist.at("X"), (std::vector<double>{0.0}));
  EXPECT_EQ(f.hand.size(), f.wrist.size());
  EXPECT_EQ(&f.group(JointGroup::kWrist), &f.wrist);
}

TEST(PoseFile, CommentsQuotesAndBareLabels) {
  const PoseFile f = parsePoseFile(
      "# header\nhand:\n  \"0\": [0.4, 0.45, 0.45, 0.45, 0.45]  # a circle\n  A: [0,0,0,0,0]\n"
      "  1: [0, 1, 0, 0, 0]\n  no: [1, 1, 1, 1, 1]\n"
      "wrist:\n  \"0\": 1.0\n  A: 0.5 # note\n  7: [0.25]\n",
      "t.yaml");
  EXPECT_EQ(f.hand.at("0")[1], 0.45);
  EXPECT_EQ(f.hand.at("A").size(), 5u);
  // Unquoted keys are labels as written: the integer 1 is "1", YAML 1.1's boolean no is "no".
  EXPECT_EQ(f.hand.at("1"), (std::vector<double>{0, 1, 0, 0, 0}));
  EXPECT_EQ(f.hand.count("no"), 1u);
  EXPECT_EQ(f.wrist.at("A"), (std::vector<double>{0.5}));
  EXPECT_EQ(f.wrist.at("7"), (std::vector<double>{0.25}));
  EXPECT_EQ(why(""), "accepted");
  EXPECT_EQ(why("hand:\n"), "accepted");
}

TEST(PoseFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(why("hand:\n  \"1\": [0, x, 0, 0, 0]\n"), "p.yaml:2:12: hand '1': 'x' is not a number");
  EXPECT_EQ(why("arm:\n  a: 1\n"),
            "p.yaml:1:1: unknown top-level key 'arm' (expected hand or wrist)");
  EXPECT_EQ(why("wrist:\n  \"1\": 0.5\n  1: 0.6\n"), "p.yaml:3:3: wrist '1' given twice");
  EXPECT_EQ(why("hand:\n  \"1\": [0, 1, 0]\n"), "p.yaml:2:8: hand '1': 3 values, the hand needs 5");
  EXPECT_EQ(why("wrist:\n  C: [0.5, 0.5]\n"), "p.yaml:2:6: wrist 'C': 2 values, the wrist needs 1");
  EXPECT_EQ(why("wrist:\n  C: {a: 1}\n"),
            "p.yaml:2:6: wrist 'C': expected a number or a list of numbers");
  EXPECT_EQ(why("hand: [1, 2]\n"), "p.yaml:1:7: 'hand' must be a map of label: targets");
  EXPECT_EQ(why("- 1\n"), "p.yaml:1:1: expected the maps hand: and wrist:");
  // Non-finite and out-of-range values are refused, by key.
  EXPECT_EQ(why("wrist:\n  C: .nan\n"), "p.yaml:2:6: wrist 'C': .nan is not finite");
  EXPECT_EQ(why("wrist:\n  C: -.inf\n"), "p.yaml:2:6: wrist 'C': -.inf is not finite");
  EXPECT_EQ(why("hand:\n  \"7\": [0, 1, 1.5, 0, 1]\n"),
            "p.yaml:2:15: hand '7': 1.5 is outside [0,1]");
  EXPECT_EQ(why("wrist:\n  C: -0.1\n"), "p.yaml:2:6: wrist 'C': -0.1 is outside [0,1]");
  // Syntax errors carry yaml-cpp's position too.
  EXPECT_EQ(why("hand:\n  \"1\": [0, 1\n").rfind("p.yaml:", 0), 0u);
  EXPECT_NE(why("hand:\n  \"1\": [0, 1\n").find("p.yaml:3:"), std::string::npos)
      << why("hand:\n  \"1\": [0, 1\n");
  try {
    readPoseFile("/nonexistent/poses.yaml");
    FAIL();
  } catch (const TableFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/poses.yaml: cannot open: does not exist");
  }
  // A directory or a FIFO is refused by stat(), before yaml-cpp could read a directory as an
  // empty table or block on the FIFO (issue 15).
  try {
    readPoseFile("/tmp");
    FAIL();
  } catch (const TableFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp: cannot open: is a directory, not a file");
  }
}
