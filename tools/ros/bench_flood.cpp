// bench_flood: a frame flood into classifier_node (issue 15). Publishes HandFrames on
// /hand_data_static and /hand_data_dynamic (as leap_motion_node does: every frame on both) at
// ~rate for ~seconds, then prints what the node handled, what it lost and its memory:
//   - sent: frames published, and the rate the publisher achieved;
//   - handled: the frames the node's callbacks processed, read from its own status line on
//     /rosout ("classifier: frames N ..."), and the rate that makes over the flood;
//   - lost: the frames the node counted as never arrived (frame-id gaps on each topic: a
//     subscription queue that overflows drops messages before the callback), and sent minus
//     handled as a cross-check;
//   - memory: the node's resident set (VmRSS from /proc/<pid>/status; the pid from the node's
//     own XML-RPC getPid) before, at its peak during, and after the flood.
// The frames come from the hand simulator run at the flood rate (urdf/human_hand.urdf, a
// random posture sequence), so they pass validation as a real hand's would, and are stamped
// with the wall clock as the live source stamps them. Run it with launch/bench_flood.launch,
// which starts the classifier (config/classifier.yaml) and this node:
//   roslaunch sign_hand bench_flood.launch [rate:=1200] [seconds:=20] [gestures:=true]
// A benchmark, not a test: it prints numbers and fails only if the node cannot be reached.
#include <ros/network.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <xmlrpcpp/XmlRpc.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "sign_hand/HandFrame.h"
#include "sign_hand/ros/frame_conversion.h"
#include "sign_hand/sim/hand_model.h"
#include "sign_hand/sim/session_simulator.h"

namespace {

// The node's pid through its XML-RPC API (getPid), the URI from the master (lookupNode).
int nodePid(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return -1;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue pid_args, pid_result;
  pid_args[0] = ros::this_node::getName();
  if (!client.execute("getPid", pid_args, pid_result) ||
      pid_result.getType() != pid_result.TypeArray || pid_result.size() < 3)
    return -1;
  return static_cast<int>(pid_result[2]);
}

// VmRSS of `pid` in MB (-1 if unreadable).
double rssMb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1.0;
}

// The latest counts of the classifier's status line.
struct NodeCounts {
  bool seen = false;
  unsigned long frames = 0, dynamic_frames = 0, lost_static = 0, lost_dynamic = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_flood");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  const double rate = pnh.param("rate", 1200.0);
  const double seconds = pnh.param("seconds", 20.0);
  const std::string node = pnh.param<std::string>("classifier", "/classifier");
  const double settle_s = pnh.param("settle", 10.0);  // wait for the node to catch up
  if (!(rate > 0.0) || !(seconds > 0.0)) {
    ROS_FATAL("bench_flood: ~rate and ~seconds must be > 0");
    return 2;
  }

  // The frames: the simulator at the flood rate, a few seconds' worth, replayed with new ids.
  sign_hand::sim::SessionConfig config;
  config.seed = 15;
  config.tracking.fps = rate;
  const sign_hand::sim::HandModel model =
      sign_hand::sim::HandModel::load(ros::package::getPath("sign_hand") + "/urdf/human_hand.urdf");
  sign_hand::sim::SessionSimulator sim(model, config);
  const std::size_t total = static_cast<std::size_t>(rate * seconds);
  std::vector<sign_hand::HandFrame> frames(std::min(total, static_cast<std::size_t>(rate * 20.0)));
  for (auto& f : frames) f = sign_hand::toMsg(sim.next(), "leap_hands");

  NodeCounts counts;
  const std::regex frames_re(R"(^classifier: (final counts: )?frames (\d+),)");
  const std::regex dynamic_re(R"(dynamic: frames (\d+),)");
  const std::regex lost_re(R"(never arrived \(frame-id gaps\): (\d+)( static, (\d+) dynamic)?)");
  ros::Subscriber rosout = nh.subscribe<rosgraph_msgs::Log>(
      "/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& log) {
        if (log->name != node) return;
        std::smatch m;
        if (!std::regex_search(log->msg, m, frames_re)) return;
        counts.seen = true;
        counts.frames = std::stoul(m[2]);
        if (std::regex_search(log->msg, m, dynamic_re)) counts.dynamic_frames = std::stoul(m[1]);
        if (std::regex_search(log->msg, m, lost_re)) {
          counts.lost_static = std::stoul(m[1]);
          if (m[3].matched) counts.lost_dynamic = std::stoul(m[3]);
        }
      });
  ros::Publisher pub_static = nh.advertise<sign_hand::HandFrame>("hand_data_static", 1000);
  ros::Publisher pub_dynamic = nh.advertise<sign_hand::HandFrame>("hand_data_dynamic", 1000);
  ros::AsyncSpinner spinner(1);
  spinner.start();

  // Wait for the classifier: its subscription and its pid.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(60.0);
  int pid = -1;
  while (ros::ok() && ros::WallTime::now() < give_up &&
         (pub_static.getNumSubscribers() == 0 || (pid = nodePid(node)) < 0))
    ros::WallDuration(0.2).sleep();
  if (pid < 0) {
    ROS_FATAL("bench_flood: %s did not subscribe to hand_data_static within 60 s", node.c_str());
    return 1;
  }
  const bool dynamic = pub_dynamic.getNumSubscribers() > 0;
  ros::WallDuration(1.0).sleep();  // connections settle, the model is loaded
  const double rss_before = rssMb(pid);
  double rss_peak = rss_before;
  const unsigned long frames_before = counts.frames;
  const unsigned long dynamic_before = counts.dynamic_frames;

  std::printf("bench_flood: %zu frames at %.0f Hz for %.1f s into %s (pid %d, %s)\n", total, rate,
              seconds, node.c_str(), pid,
              dynamic ? "static and dynamic paths" : "static path only");
  std::fflush(stdout);
  const ros::WallTime start = ros::WallTime::now();
  ros::WallTime next_sample = start;
  std::int64_t id = 1'000'000;
  std::size_t sent = 0;
  for (; sent < total && ros::ok(); ++sent) {
    const ros::WallTime due = start + ros::WallDuration(static_cast<double>(sent) / rate);
    const ros::WallTime now = ros::WallTime::now();
    if (due > now) (due - now).sleep();
    sign_hand::HandFrame& f = frames[sent % frames.size()];
    f.leap_frame_id = id++;
    f.header.stamp = ros::Time::now();
    pub_static.publish(f);
    if (dynamic) pub_dynamic.publish(f);
    if (ros::WallTime::now() >= next_sample) {
      rss_peak = std::max(rss_peak, rssMb(pid));
      next_sample += ros::WallDuration(0.5);
    }
  }
  const double flood_s = (ros::WallTime::now() - start).toSec();

  // Let the node drain its queues and report (status lines every ~status_period).
  const ros::WallTime settle_until = ros::WallTime::now() + ros::WallDuration(settle_s);
  while (ros::ok() && ros::WallTime::now() < settle_until &&
         counts.frames + counts.lost_static < frames_before + sent) {
    rss_peak = std::max(rss_peak, rssMb(pid));
    ros::WallDuration(0.1).sleep();
  }
  ros::WallDuration(1.0).sleep();  // one more status line: the counts are final
  const double rss_after = rssMb(pid);
  rss_peak = std::max(rss_peak, rss_after);
  if (!counts.seen) {
    ROS_FATAL("bench_flood: no status line from %s on /rosout (is ~status_period short?)",
              node.c_str());
    return 1;
  }
  const unsigned long handled = counts.frames - frames_before;
  std::printf("sent:     %zu frames in %.2f s = %.1f Hz\n", sent, flood_s, sent / flood_s);
  std::printf("handled:  %lu of %zu static frames (%.3f %%) = %.1f Hz over the flood", handled,
              sent, 100.0 * handled / std::max<std::size_t>(sent, 1), handled / flood_s);
  if (dynamic) std::printf("; dynamic path %lu", counts.dynamic_frames - dynamic_before);
  std::printf("\n");
  std::printf(
      "lost:     %lu static, %lu dynamic (the node's frame-id gap counts); sent - handled "
      "= %ld\n",
      counts.lost_static, counts.lost_dynamic,
      static_cast<long>(sent) - static_cast<long>(handled));
  std::printf("memory:   VmRSS %.1f MB before, %.1f MB peak, %.1f MB after (growth x%.3f)\n",
              rss_before, rss_peak, rss_after, rss_after / rss_before);
  std::fflush(stdout);
  spinner.stop();
  return 0;
}
