<?xml version="1.0"?>
<!-- On the lab PC: the Leap Motion through LeapC (a build that found the SDK; README "Leap SDK
     on the lab PC"), the classifier, and the two servo boards on real serial ports.
       roslaunch sign_hand lab.launch hand_port:=/dev/ttyACM0 wrist_port:=/dev/ttyACM1 -->
<launch>
  <arg name="mode" default="hri"
       doc="hri (a person signs) or rri (robot A signs): picks the posture set's model."/>
  <arg name="set" default="digits"
       doc="digits, letters or all: the posture set (and model) to recognise."/>
  <arg name="model" default="$(find sign_hand)/config/models/$(arg mode)_$(arg set).model"
       doc="The classifier's model file."/>
  <arg name="gestures" default="false"
       doc="Spot the dynamic gestures too (config/models/gestures.model)."/>
  <arg name="hand_port" default="/dev/ttyACM0"
       doc="Serial device of the hand board (five linear motors)."/>
  <arg name="wrist_port" default="/dev/ttyACM1"
       doc="Serial device of the wrist board (servo)."/>
  <arg name="enabled_on_start" default="false"
       doc="Motors start disabled unless true; /enable_motors_hand and /enable_motors_wrist switch them."/>
  <arg name="emulate" default="false"
       doc="Stand-in boards on ptys instead of the real ports (bench testing without the hand)."/>
  <arg name="parent_frame" default="world"
       doc="TF: the frame the Leap is mounted in (world, or the robot's base)."/>
  <arg name="leap_xyz" default="0 0 0"
       doc="TF: the device's origin in parent_frame, 'x y z' in m."/>
  <arg name="leap_rpy" default="0 0 0"
       doc="TF: 'roll pitch yaw' in rad of the device's REP 103-aligned frame (x away from the user, y to the user's left, z up) in parent_frame."/>
  <arg name="markers" default="false"
       doc="Publish the tracked hand as rviz markers on hand_markers."/>

  <include file="$(find sign_hand)/launch/pipeline.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="set" value="$(arg set)"/>
    <arg name="source" value="leapc"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="gestures" value="$(arg gestures)"/>
    <arg name="emulate" value="$(arg emulate)"/>
    <arg name="hand_port" value="$(arg hand_port)"/>
    <arg name="wrist_port" value="$(arg wrist_port)"/>
    <arg name="enabled_on_start" value="$(arg enabled_on_start)"/>
    <arg name="wait_for_subscribers" value="0"/>
    <arg name="start_delay" value="0.0"/>
    <arg name="parent_frame" value="$(arg parent_frame)"/>
    <arg name="leap_xyz" value="$(arg leap_xyz)"/>
    <arg name="leap_rpy" value="$(arg leap_rpy)"/>
    <arg name="markers" value="$(arg markers)"/>
  </include>
</launch>
