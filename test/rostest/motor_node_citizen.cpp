// The motor node as a citizen of a larger graph: its board's health on /diagnostics (ERROR while
// the serial port is gone, OK again once it is back), the ~enable service answering with the
// state the board reached, and ~trajectory_rate retuned through dynamic_reconfigure. Every wait
// is a generous deadline, never a timing assertion.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/SetBool.h>

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "command_topics.h"
#include "diagnostics_log.h"
#include "sign_hand/Prediction.h"

namespace {

using sign_hand_test::Topic;
using sign_hand_test::waitFor;

sign_hand_test::DiagnosticsLog g_diagnostics;
Topic g_written;
std::atomic<int> g_board_enabled{-1};

void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) { g_diagnostics.add(*m); }

void onWritten(const sign_hand::MotorCommand::ConstPtr& m) { g_written.add(*m); }
void onBoardEnabled(const std_msgs::Bool::ConstPtr& m) { g_board_enabled = m->data ? 1 : 0; }

TEST(MotorNodeCitizen, VanishedPortTurnsTheBoardErrorThenOk) {
  // The flaky board hangs up after its third frame: ERROR while its port is gone ...
  ASSERT_TRUE(waitFor(
      [] {
        for (int level : g_diagnostics.levels("flaky_hand_motor_node", "board"))
          if (level == diagnostic_msgs::DiagnosticStatus::ERROR) return true;
        return false;
      },
      20.0))
      << "no ERROR status for the flaky board";
  // ... and OK once the port is back and the node has reconnected.
  ASSERT_TRUE(waitFor(
      [] {
        const std::vector<int> l = g_diagnostics.levels("flaky_hand_motor_node", "board");
        bool error_seen = false;
        for (int level : l) {
          if (level == diagnostic_msgs::DiagnosticStatus::ERROR) error_seen = true;
          if (error_seen && level == diagnostic_msgs::DiagnosticStatus::OK) return true;
        }
        return false;
      },
      20.0))
      << "the flaky board's status never returned to OK";
  EXPECT_NE(g_diagnostics.value("flaky_hand_motor_node", "disconnects"), "0");
  // The steady board was OK throughout, and says so with its counters.
  const std::vector<int> steady = g_diagnostics.levels("hand_motor_node", "board");
  ASSERT_FALSE(steady.empty());
  EXPECT_EQ(steady.back(), diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(g_diagnostics.value("hand_motor_node", "connected"), "True");
}

TEST(MotorNodeCitizen, EnableServiceAnswersWithTheStateReached) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("hand_motor_node/enable", 20000));
  ASSERT_TRUE(waitFor([] { return g_board_enabled == 1; })) << "the board never got enabled";
  std_srvs::SetBool srv;
  srv.request.data = false;
  ASSERT_TRUE(ros::service::call("hand_motor_node/enable", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NE(srv.response.message.find("disabled"), std::string::npos) << srv.response.message;
  // The board itself reports torque off (the emulator's latched ~enabled).
  EXPECT_TRUE(waitFor([] { return g_board_enabled == 0; }));
  srv.request.data = true;
  ASSERT_TRUE(ros::service::call("hand_motor_node/enable", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_TRUE(waitFor([] { return g_board_enabled == 1; }));
  // The thesis' Bool topic still works beside the service.
  ros::Publisher enable_pub = nh.advertise<std_msgs::Bool>("enable_motors_hand", 1);
  ASSERT_TRUE(waitFor([&] { return enable_pub.getNumSubscribers() > 0; }));
  std_msgs::Bool off;
  off.data = false;
  enable_pub.publish(off);
  EXPECT_TRUE(waitFor([] { return g_board_enabled == 0; }));
  srv.request.data = true;
  ASSERT_TRUE(ros::service::call("hand_motor_node/enable", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
}

// The samples written for one play of the hand's "grab" (2.4 s) at the node's current rate.
std::size_t grabSamples(ros::Publisher& pub) {
  const std::size_t from = g_written.size();
  sign_hand::Prediction p;
  p.header.stamp = ros::Time::now();
  p.label = "grab";
  p.kind = sign_hand::Prediction::KIND_DYNAMIC;
  p.confidence = 1.0f;
  pub.publish(p);
  ros::WallDuration(3.2).sleep();  // the trajectory and its last ACK
  std::size_t n = 0;
  const auto written = g_written.copy();
  for (std::size_t i = from; i < written.size(); ++i)
    if (written[i].label == "grab") ++n;
  return n;
}

TEST(MotorNodeCitizen, TrajectoryRateRetunedLive) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<sign_hand::Prediction>("position_hand", 5);
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0; }));
  const std::size_t at_default = grabSamples(pub);  // 50 Hz: up to 121 samples
  ASSERT_TRUE(ros::service::waitForService("hand_motor_node/set_parameters", 20000));
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter rate;
  rate.name = "trajectory_rate";
  rate.value = 5.0;
  srv.request.config.doubles.push_back(rate);
  ASSERT_TRUE(ros::service::call("hand_motor_node/set_parameters", srv));
  ASSERT_FALSE(srv.response.config.doubles.empty());
  EXPECT_DOUBLE_EQ(srv.response.config.doubles[0].value, 5.0);
  const std::size_t at_5hz = grabSamples(pub);  // ceil(2.4 * 5) + 1 = 13 samples
  EXPECT_GE(at_5hz, 11u);
  EXPECT_LE(at_5hz, 14u);
  EXPECT_GT(at_default, 3 * at_5hz) << at_default << " samples at 50 Hz, " << at_5hz << " at 5";
  EXPECT_EQ(g_diagnostics.value("hand_motor_node", "trajectory rate (Hz)"), "5");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "motor_node_citizen_test");
  ros::NodeHandle nh;
  ros::Subscriber diag = nh.subscribe("/diagnostics", 100, onDiagnostics);
  ros::Subscriber written = nh.subscribe("hand_motor_node/commands_written", 200, onWritten);
  ros::Subscriber enabled = nh.subscribe("hand_servo_emulator/enabled", 5, onBoardEnabled);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
