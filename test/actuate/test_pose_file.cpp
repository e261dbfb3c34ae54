// config/poses.yaml read without ROS (RRI's robot A performs its commands).
#include <gtest/gtest.h>

#include <string>

#include "sign_hand/actuate/pose_file.h"

using namespace sign_hand::actuate;

TEST(PoseFile, ReadsTheBundledTable) {
  const PoseFile f = readPoseFile(std::string(SIGN_HAND_SOURCE_DIR) + "/config/poses.yaml");
  ASSERT_EQ(f.hand.count("1"), 1u);
  EXPECT_EQ(f.hand.at("1"), (std::vector<double>{0.0, 1.0, 0.0, 0.0, 0.0}));  // thesis 3.2
  EXPECT_EQ(f.wrist.at("C"), (std::vector<double>{1.0}));
  EXPECT_EQ(f.wrist.at("X"), (std::vector<double>{0.0}));
  EXPECT_EQ(f.hand.size(), f.wrist.size());
}

TEST(PoseFile, CommentsQuotesAndBareLabels) {
  const PoseFile f = parsePoseFile(
      "# header\nhand:\n  \"0\": [0.4, 0.45, 0.45, 0.45, 0.45]  # a circle\n  A: [0,0,0,0,0]\n"
      "wrist:\n  \"0\": 1.0\n  A: 0.5 # note\n",
      "t.yaml");
  EXPECT_EQ(f.hand.at("0")[1], 0.45);
  EXPECT_EQ(f.hand.at("A").size(), 5u);
  EXPECT_EQ(f.wrist.at("A"), (std::vector<double>{0.5}));
}

TEST(PoseFile, ErrorsNameFileAndLine) {
  auto why = [](const std::string& text) {
    try {
      parsePoseFile(text, "p.yaml");
    } catch (const PoseFileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(why("hand:\n  \"1\": [0, x, 0, 0, 0]\n"), "p.yaml:2: label '1': 'x' is not a number");
  EXPECT_EQ(why("arm:\n"), "p.yaml:1: unknown top-level key 'arm' (expected hand or wrist)");
  EXPECT_EQ(why("  \"1\": 0.5\n"), "p.yaml:1: entry outside the hand: or wrist: map");
  EXPECT_EQ(why("wrist:\n  \"1\": 0.5\n  \"1\": 0.6\n"), "p.yaml:3: label '1' given twice");
  EXPECT_EQ(why("hand:\n  \"1\": [0, 1\n"), "p.yaml:2: label '1': list without a closing ']'");
  EXPECT_NE(why("").find("accepted"), std::string::npos);
  EXPECT_THROW(readPoseFile("/nonexistent/poses.yaml"), PoseFileError);
}
