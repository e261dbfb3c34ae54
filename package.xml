<?xml version="1.0"?>
<package format="3">
  <name>sign_hand</name>
  <version>0.1.0</version>
  <description>
    Teaching a 3D-printed tendon-driven robot hand sign language by watching: a Leap Motion
    frame source, a static-posture (SVM) and dynamic-gesture (ND-DTW) classifier, and motor
    nodes that drive a five-finger hand and a one-axis wrist over USB serial.
    Re-creates the system of the 2018 thesis in ../shared/seed; see README.md.
  </description>
  <maintainer email="lab@sign-hand.invalid">sign_hand lab</maintainer>
  <license>BSD-3-Clause</license>

  <!-- rosdep keys (rosdep/base.yaml and the ROS distribution), for everything CMakeLists.txt
       finds and every launch file starts, so that rosdep installs them (README "ROS Noetic lab PC"). -->
  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>libsvm-dev</depend>
  <depend>liburdfdom-dev</depend>
  <depend>liburdfdom-headers-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>zlib</depend>
  <!-- the evaluation figures (eval/figure.cpp), found with pkg-config; rosdep has no `cairo` key -->
  <depend>libcairo2-dev</depend>
  <build_depend>pkg-config</build_depend>
  <!-- CLI11 has no rosdep key on focal (`cli11: focal null`): third_party/CLI11 stands in -->
  <!-- the servo boards' firmware (firmware/), built when avr-g++ is found -->
  <build_depend>gcc-avr</build_depend>
  <build_depend>avr-libc</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- launch/view_robot.launch -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>yaml-cpp</test_depend>
</package>
