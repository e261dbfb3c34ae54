// leapc_double.test: the real LeapC source against the LeapC test double playing
// test/leapc_double/scripts/lab_session.txt. This node watches /hand_data_static and
// /leap_motion/status, then reads what the double recorded of the client's calls.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/String.h>

#include "sign_hand/HandFrame.h"

namespace {

// What lab_session.txt plays (mm in the script; m here).
constexpr double kPalmX0 = 0.012, kPalmY = 0.200, kPalmZ = -0.035;  // x grows 1 mm a frame
constexpr double kLatency = 0.025;                                  // frames stamped 25 ms early
constexpr double kSpeed = 0.1;                                      // 1 mm a frame at 100 Hz, m/s

struct Received {
  sign_hand::HandFrame frame;
  double received = 0.0;  // ROS time at the callback
};

std::vector<Received> g_frames;
std::vector<std::string> g_status;                   // distinct consecutive values
std::vector<sign_hand::HandFrame> g_default_frames;  // from default_device/

void onFrame(const sign_hand::HandFrame& m) { g_frames.push_back({m, ros::Time::now().toSec()}); }
void onDefaultFrame(const sign_hand::HandFrame& m) { g_default_frames.push_back(m); }
void onStatus(const std_msgs::String& m) {
  if (g_status.empty() || g_status.back() != m.data) g_status.push_back(m.data);
}

// The transitions the script must cause, in order (the first no_service may come before this
// node subscribes).
const std::vector<std::string> kExpected = {"no_device",  "tracking",  "no_device", "tracking",
                                            "no_service", "no_device", "tracking"};

bool hasSubsequence(const std::vector<std::string>& seq, const std::vector<std::string>& sub) {
  size_t i = 0;
  for (const auto& s : seq)
    if (i < sub.size() && s == sub[i]) ++i;
  return i == sub.size();
}

constexpr size_t kValidFrames = 60 + 30 + 30 + 30;  // device 1's four hand phases

size_t validFrames() {
  size_t n = 0;
  for (const auto& r : g_frames) n += r.frame.valid;
  return n;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + " ";
  return s;
}

TEST(LeapcDouble, SessionThroughTheRealSource) {
  ros::NodeHandle pnh("~");
  const double timeout = pnh.param("timeout", 40.0);
  const std::string stats_file = pnh.param<std::string>("stats_file", "");

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline &&
         !(hasSubsequence(g_status, kExpected) && validFrames() >= kValidFrames)) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.3).sleep();  // the idle service after the script: no more frames expected
  ros::spinOnce();
  ASSERT_TRUE(hasSubsequence(g_status, kExpected)) << "status went: " << joined(g_status);

  // Frames in each phase of the session. Frames and ~status come on two topics, whose order
  // ROS does not keep, so invalid frames are told apart by their ids: a tracking frame without
  // a hand has a new id, the frames saying "device or service lost" repeat the last one.
  size_t valid = 0, gone_from_view = 0, lost = 0, tip_speed_checked = 0;
  std::int64_t previous_id = 0;  // before any tracking frame the lost frames carry id 0
  double stamp_delay_sum = 0.0, stamp_delay_min = 1e9, stamp_delay_max = -1e9;
  bool ids_restarted = false;
  std::int64_t last_valid_id = 0;
  for (const Received& r : g_frames) {
    const sign_hand::HandFrame& f = r.frame;
    EXPECT_EQ(f.header.frame_id, "leap_hands");
    const bool new_id = f.leap_frame_id != previous_id;
    previous_id = f.leap_frame_id;
    if (!f.valid) {
      EXPECT_EQ(f.hands_in_view, 0);
      ++(new_id ? gone_from_view : lost);
      continue;
    }
    EXPECT_TRUE(new_id);
    ++valid;
    // Units (mm -> m) and axes (the Leap frame as it is: x right, y up, z toward the user).
    const double k = std::round((f.palm_position[0] - kPalmX0) * 1000.0);
    ASSERT_GE(k, 0.0) << "a frame from the other device (x 999 mm) or a wrong axis: x "
                      << f.palm_position[0];
    ASSERT_LT(k, 60.0) << "x " << f.palm_position[0];
    EXPECT_NEAR(f.palm_position[0], kPalmX0 + k * 1e-3, 1e-6);
    EXPECT_NEAR(f.palm_position[1], kPalmY, 1e-6);
    EXPECT_NEAR(f.palm_position[2], kPalmZ, 1e-6);
    EXPECT_NEAR(f.palm_velocity[0], kSpeed, 1e-6);  // mm/s -> m/s
    EXPECT_NEAR(f.palm_velocity[1], 0.0, 1e-6);
    EXPECT_NEAR(f.palm_normal[1], -1.0, 1e-6);     // palm down
    EXPECT_NEAR(f.hand_direction[2], -1.0, 1e-6);  // fingers away from the user
    EXPECT_EQ(f.hand_side, sign_hand::HandFrame::SIDE_RIGHT);
    EXPECT_FLOAT_EQ(f.confidence, 1.0f);
    EXPECT_EQ(f.hands_in_view, 1);
    // The index tip: its carpal end at palm + (-15, 0, -40) mm, then four 20 mm bones along -z.
    const auto& index = f.fingers[1];
    EXPECT_NEAR(index.tip_position[0], f.palm_position[0] - 0.015, 1e-6);
    EXPECT_NEAR(index.tip_position[1], kPalmY, 1e-6);
    EXPECT_NEAR(index.tip_position[2], kPalmZ - 0.040 - 0.080, 1e-6);
    EXPECT_NEAR(f.fingers[1].direction[2], -1.0, 1e-6);
    if (index.tip_velocity[0] != 0.0f) {  // differentiated over the LeapC timestamps
      EXPECT_NEAR(index.tip_velocity[0], kSpeed, 1e-3);
      ++tip_speed_checked;
    }
    // Stamps: the tracking time (the double stamps a frame 25 ms before handing it out).
    const double delay = r.received - f.header.stamp.toSec();
    stamp_delay_sum += delay;
    stamp_delay_min = std::min(stamp_delay_min, delay);
    stamp_delay_max = std::max(stamp_delay_max, delay);
    if (f.leap_frame_id <= last_valid_id) ids_restarted = true;
    last_valid_id = f.leap_frame_id;
  }
  const double mean_delay = valid ? stamp_delay_sum / valid : 0.0;
  std::printf(
      "leapc_double: %zu valid frames; receipt - stamp: mean %.4f s, min %.4f s, max %.4f s\n",
      valid, mean_delay, stamp_delay_min, stamp_delay_max);
  std::printf(
      "leapc_double: invalid frames: %zu with the hand out of view, %zu with no device or "
      "service\n",
      gone_from_view, lost);
  EXPECT_EQ(valid, kValidFrames);  // every frame of device 1, none of device 2's
  EXPECT_GT(tip_speed_checked, 100u);
  EXPECT_EQ(gone_from_view, 20u);  // the nohand step
  // Unplugged 0.5 s, the service gone 1.5 s (plus whatever of the 2 s before it came up this
  // node saw): an invalid frame every 0.1 s.
  EXPECT_GE(lost, 3u + 10u);
  EXPECT_TRUE(ids_restarted) << "the double restarts frame ids at re-plug";
  // Stamped with the tracking time: never later than receipt minus the service's delay (a
  // stamp taken on arrival would be ~25 ms late), and not days off (an unmapped LeapC clock).
  EXPECT_GE(stamp_delay_min, kLatency - 0.002);
  EXPECT_LT(stamp_delay_max, kLatency + 0.5);

  // What the client did that only the double saw.
  std::ifstream in(stats_file);
  ASSERT_TRUE(in.good()) << stats_file;
  std::string line;
  std::vector<double> fail_rates;
  bool multi_device = false, subscribed_chosen = false, subscribed_other = false, screentop = false;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "fail_polls") {
      double seconds = 0, polls = 0, rate = 0;
      w >> seconds >> polls >> rate;
      fail_rates.push_back(rate);
      std::printf(
          "leapc_double: %.0f LeapPollConnection calls in %.1f s of fast failures (%.1f /s)\n",
          polls, seconds, rate);
    } else if (key == "connection_flags") {
      unsigned flags = 0;
      w >> flags;
      multi_device = flags & 1u;
    } else if (key == "subscribe") {
      unsigned id = 0;
      w >> id;
      subscribed_chosen |= id == 1;
      subscribed_other |= id == 2;
    } else if (key == "set_tracking_mode") {
      unsigned id = 0;
      int mode = -1;
      w >> id >> mode;
      screentop |= id == 1 && mode == 2;  // eLeapTrackingMode_ScreenTop on the chosen device
    }
  }
  ASSERT_EQ(fail_rates.size(), 2u);
  for (double rate : fail_rates)
    EXPECT_LT(rate, 20.0) << "LeapPollConnection spins when it fails fast";
  EXPECT_TRUE(multi_device);
  EXPECT_TRUE(subscribed_chosen);
  EXPECT_FALSE(subscribed_other);
  EXPECT_TRUE(screentop);
}

// The connection for the service's default device: not multi-device aware, no subscription,
// the tracking mode through LeapSetTrackingMode, only the preferred (left) hand.
TEST(LeapcDouble, DefaultDevice) {
  ros::NodeHandle pnh("~");
  const ros::WallTime deadline =
      ros::WallTime::now() + ros::WallDuration(pnh.param("timeout", 40.0));
  auto valid = [] {
    size_t n = 0;
    for (const auto& f : g_default_frames) n += f.valid;
    return n;
  };
  while (ros::ok() && ros::WallTime::now() < deadline && valid() < 30) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_EQ(valid(), 30u);
  for (const auto& f : g_default_frames) {
    if (!f.valid) continue;
    EXPECT_EQ(f.hand_side, sign_hand::HandFrame::SIDE_LEFT);
    EXPECT_NEAR(f.palm_position[1], kPalmY, 1e-6);
  }
  std::ifstream in(pnh.param<std::string>("default_stats_file", ""));
  ASSERT_TRUE(in.good());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("connection_flags 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("set_tracking_mode 0 0\n"), std::string::npos)
      << text;  // desktop, the default
  EXPECT_EQ(text.find("subscribe"), std::string::npos) << text;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "leapc_double_test");
  // Subscribed before either test runs, so neither node's frames are missed.
  ros::NodeHandle nh;
  ros::Subscriber frames = nh.subscribe("hand_data_static", 1000, onFrame);
  ros::Subscriber status = nh.subscribe("leap_motion/status", 20, onStatus);
  ros::Subscriber default_frames =
      nh.subscribe("default_device/hand_data_static", 1000, onDefaultFrame);
  return RUN_ALL_TESTS();
}
