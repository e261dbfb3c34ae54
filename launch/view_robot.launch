<?xml version="1.0"?>
<!-- Robot B in rviz beside the tracked hand (with replay: hand_markers on /hand_markers, the Leap
     frame placed in robot B's tree by leap_frame_publisher): the robot hand's URDF (urdf/robot_hand.urdf) on robot_description,
     robot_state_publisher, and robot_joint_states turning the commands the motor nodes wrote
     into joint angles. The motor nodes are not started here; start them (or the whole
     pipeline) beside it, or pass replay:=true to run the replay pipeline so robot B moves with
     the demo:
       roslaunch sign_hand view_robot.launch replay:=true mode:=rri set:=letters
       roslaunch sign_hand view_robot.launch rviz:=false      (headless: tf only)
     rviz is the Debian package `rviz` (not installed by scripts/common.sh: tests need no GUI);
     scripts/view_robot.sh installs it when first asked for the view. -->
<launch>
  <arg name="rviz" default="true"
       doc="Start rviz with config/robot_hand.rviz; false for a headless run (tf only)."/>
  <arg name="urdf" default="$(find sign_hand)/urdf/robot_hand.urdf"
       doc="The robot hand's URDF, loaded as robot_description."/>
  <arg name="replay" default="false"
       doc="Also run launch/pipeline.launch on a recording, servo boards emulated, so robot B moves."/>
  <arg name="mode" default="rri"
       doc="With replay: hri or rri, picks the recording and the model."/>
  <arg name="set" default="digits"
       doc="With replay: digits or letters, picks the recording and the model."/>
  <arg name="bag" default="$(find sign_hand)/datasets/demo_$(arg mode)_$(arg set).bag"
       doc="With replay: the recording to play."/>
  <arg name="rate" default="1.0"
       doc="With replay: replay speed (1 = real time)."/>
  <arg name="loop" default="true"
       doc="With replay: start the recording again at the end."/>
  <arg name="output" default="screen"
       doc="Where node output goes: screen or log."/>
  <arg name="leap_xyz" default="0 0.35 0"
       doc="With replay: where the Leap frame (and so the tracked hand's markers) sits relative to robot B's forearm, 'x y z' in m."/>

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
    <arg name="markers" value="true"/>
    <arg name="parent_frame" value="forearm"/>
    <arg name="leap_xyz" value="$(arg leap_xyz)"/>
  </include>
</launch>
