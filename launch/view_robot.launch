<?xml version="1.0"?>
<!-- Robot B in rviz: the robot hand's URDF (urdf/robot_hand.urdf) on robot_description,
     robot_state_publisher, and robot_joint_states turning the commands the motor nodes wrote
     into joint angles. The motor nodes are not started here; start them (or the whole
     pipeline) beside it, or pass replay:=true to run the replay pipeline so robot B moves with
     the demo:
       roslaunch sign_hand view_robot.launch replay:=true mode:=rri set:=letters
       roslaunch sign_hand view_robot.launch rviz:=false      (headless: tf only)
     rviz is the Debian package `rviz` (not installed by scripts/common.sh: tests need no GUI);
     scripts/view_robot.sh installs it when first asked for the view. -->
<launch>
  <!-- Start rviz with config/robot_hand.rviz; false for a headless run (tf only). -->
  <arg name="rviz" default="true"/>
  <arg name="urdf" default="$(find sign_hand)/urdf/robot_hand.urdf"/>
  <!-- Also run launch/pipeline.launch on a recording, servo boards emulated; its arguments: -->
  <arg name="replay" default="false"/>
  <arg name="mode" default="rri"/>
  <arg name="set" default="digits"/>
  <arg name="bag" default="$(find sign_hand)/datasets/demo_$(arg mode)_$(arg set).bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="loop" default="true"/>
  <arg name="output" default="screen"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"
        output="$(arg output)"/>
  <node name="robot_joint_states" pkg="sign_hand" type="robot_joint_states" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/robot_joint_states.yaml"/>
  </node>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz"
        args="-d $(find sign_hand)/config/robot_hand.rviz"/>

  <include if="$(arg replay)" file="$(find sign_hand)/launch/pipeline.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="set" value="$(arg set)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="loop" value="$(arg loop)"/>
    <arg name="emulate" value="true"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
