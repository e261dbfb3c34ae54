<?xml version="1.0"?>
<!-- Robot-robot interaction in the loop (thesis 4.1, RRI): robot A performs a sequence of
     postures - the simulator renders its hand (urdf/robot_hand.urdf) at the pose table's
     commands (config/poses.yaml) through the simulated Leap, with its noise and faults - the
     classifier recognises them with the RRI model, and robot B's motor nodes send the same
     commands to its (emulated) servo boards. test/rostest/closed_loop_rri.test checks that
     robot B's commands are robot A's, in order.
       roslaunch sign_hand closed_loop.launch set:=letters sequence:="A C I L X Y"
       roslaunch sign_hand closed_loop.launch view:=true      (robot B in rviz too) -->
<launch>
  <!-- The RRI model's posture set (config/models/rri_<set>.model) and what robot A signs
       (space separated; "" = random postures of the whole RRI set, forever). -->
  <arg name="set" default="digits"/>
  <arg name="sequence" default="0 1 2 3 4 5 6 7 8 9"/>
  <!-- Robot A's session: seed and mounting (robot<subject>; training used robot00-09). -->
  <arg name="seed" default="3"/>
  <!-- Robot B: emulated boards (or real serial devices with emulate:=false). -->
  <arg name="emulate" default="true"/>
  <arg name="hand_port" default="/dev/ttyACM0"/>
  <arg name="wrist_port" default="/dev/ttyACM1"/>
  <arg name="hand_link" default="/tmp/sign_hand_closed_loop_hand"/>
  <arg name="wrist_link" default="/tmp/sign_hand_closed_loop_wrist"/>
  <!-- Show robot B (view_robot.launch; rviz:=false for tf only). -->
  <arg name="view" default="false"/>
  <arg name="rviz" default="true"/>
  <arg name="output" default="screen"/>

  <include file="$(find sign_hand)/launch/pipeline.launch">
    <arg name="mode" value="rri"/>
    <arg name="set" value="$(arg set)"/>
    <arg name="source" value="simulator"/>
    <arg name="sim_seed" value="$(arg seed)"/>
    <arg name="sim_sequence" value="$(arg sequence)"/>
    <arg name="emulate" value="$(arg emulate)"/>
    <arg name="hand_port" value="$(arg hand_port)"/>
    <arg name="wrist_port" value="$(arg wrist_port)"/>
    <arg name="hand_link" value="$(arg hand_link)"/>
    <arg name="wrist_link" value="$(arg wrist_link)"/>
    <arg name="wait_for_subscribers" value="1"/>
    <arg name="start_delay" value="2.0"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <include if="$(arg view)" file="$(find sign_hand)/launch/view_robot.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
