// leap_frame_publisher: places the Leap device frame in TF (tf2_ros static transforms, latched on
// /tf_static), so rviz and tf2 can put the tracked hand into the robot's world.
//
// The Leap's own axes (frame `leap_hands`, stamped on every HandFrame): origin on the device's
// top centre, x to the user's right, y up (away from the device), z toward the user; right-handed.
// That is not REP 103's body convention (x forward, y left, z up), so the mounting pose is given
// for a REP 103-aligned device frame (`leap_hands_rep103`: x away from the user, y to the user's
// left, z up), which is what a robot's base frame uses: all zeros = the device flat at the
// parent's origin, looking up, with the user on the parent's -x side.
//
// Parameters (launch/pipeline.launch passes them; config/leap_frame.yaml documents them):
//   ~parent_frame  the frame the device is mounted in (world, or the robot's base)
//   ~frame_id      the Leap frame (leap_motion's ~frame_id)
//   ~rep103_frame  the REP 103-aligned device frame; "" = not published
//   ~xyz           "x y z", m: the device's origin in the parent
//   ~rpy           "roll pitch yaw", rad (fixed axes X, Y, Z, as URDF): the REP 103 device
//                  frame's orientation in the parent
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Three finite numbers from "a b c", or an error naming the parameter.
bool parseTriple(const std::string& name, const std::string& text, double out[3],
                 std::string& error) {
  std::istringstream in(text);
  for (int i = 0; i < 3; ++i)
    if (!(in >> out[i]) || !std::isfinite(out[i])) {
      error = name + ": expected three finite numbers, got '" + text + "'";
      return false;
    }
  std::string rest;
  if (in >> rest) {
    error = name + ": expected three numbers, got more: '" + text + "'";
    return false;
  }
  return true;
}

geometry_msgs::TransformStamped makeTransform(const std::string& parent, const std::string& child,
                                              const tf2::Vector3& t, const tf2::Quaternion& q) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = t.x();
  m.transform.translation.y = t.y();
  m.transform.translation.z = t.z();
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "leap_frame");
  ros::NodeHandle pnh("~");
  const std::string parent = pnh.param<std::string>("parent_frame", "world");
  const std::string leap = pnh.param<std::string>("frame_id", "leap_hands");
  const std::string rep103 = pnh.param<std::string>("rep103_frame", "leap_hands_rep103");
  double xyz[3], rpy[3];
  std::string error;
  if (!parseTriple(pnh.resolveName("xyz"), pnh.param<std::string>("xyz", "0 0 0"), xyz, error) ||
      !parseTriple(pnh.resolveName("rpy"), pnh.param<std::string>("rpy", "0 0 0"), rpy, error)) {
    ROS_FATAL_NAMED("leap", "leap_frame: %s", error.c_str());
    return 2;
  }
  if (parent.empty() || leap.empty() || parent == leap || rep103 == leap || rep103 == parent) {
    ROS_FATAL_NAMED("leap",
                    "leap_frame: ~parent_frame '%s', ~frame_id '%s' and ~rep103_frame '%s' must "
                    "be distinct, the first two non-empty",
                    parent.c_str(), leap.c_str(), rep103.c_str());
    return 2;
  }
  // The Leap axes in the REP 103 device frame: x_leap = -y, y_leap = +z, z_leap = -x (columns).
  const tf2::Matrix3x3 leap_in_rep103(0, 0, -1,  //
                                      -1, 0, 0,  //
                                      0, 1, 0);
  tf2::Quaternion q_rep103_leap;
  leap_in_rep103.getRotation(q_rep103_leap);
  tf2::Quaternion q_mount;
  q_mount.setRPY(rpy[0], rpy[1], rpy[2]);
  const tf2::Vector3 origin(xyz[0], xyz[1], xyz[2]);

  // parent -> leap_hands (what HandFrame is stamped in), and leap_hands -> the REP 103 frame.
  std::vector<geometry_msgs::TransformStamped> transforms;
  transforms.push_back(makeTransform(parent, leap, origin, (q_mount * q_rep103_leap).normalized()));
  if (!rep103.empty())
    transforms.push_back(
        makeTransform(leap, rep103, tf2::Vector3(0, 0, 0), q_rep103_leap.inverse().normalized()));
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(transforms);
  ROS_INFO_NAMED("leap",
                 "leap_frame: %s -> %s at xyz [%g %g %g] m, rpy [%g %g %g] rad (REP 103 device "
                 "axes)%s%s",
                 parent.c_str(), leap.c_str(), xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2],
                 rep103.empty() ? "" : "; REP 103-aligned child ", rep103.c_str());
  ros::spin();
  return 0;
}
