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
  <arg name="set" default="digits"
       doc="The RRI model's posture set (config/models/rri_&lt;set&gt;.model): digits, letters or all."/>
  <arg name="sequence" default="0 1 2 3 4 5 6 7 8 9"
       doc="What robot A signs, space separated; empty = random postures of the whole RRI set, forever."/>
  <arg name="seed" default="3"
       doc="Robot A's session: seed of its simulated signer and mounting (robot&lt;seed&gt;; training used robot00-09)."/>
  <arg name="emulate" default="true"
       doc="Robot B on emulated servo boards (true) or on the real serial devices hand_port and wrist_port (false)."/>
  <arg name="hand_port" default="/dev/ttyACM0"
       doc="Serial device of robot B's hand board (used when emulate is false)."/>
  <arg name="wrist_port" default="/dev/ttyACM1"
       doc="Serial device of robot B's wrist board (used when emulate is false)."/>
  <arg name="hand_link" default="/tmp/sign_hand_closed_loop_hand"
       doc="Path where the emulated hand board links its pty (used when emulate is true)."/>
  <arg name="wrist_link" default="/tmp/sign_hand_closed_loop_wrist"
       doc="Path where the emulated wrist board links its pty (used when emulate is true)."/>
  <arg name="view" default="false"
       doc="Also show robot B (launch/view_robot.launch)."/>
  <arg name="rviz" default="true"
       doc="With view: start rviz (false = robot_state_publisher and tf only)."/>
  <arg name="output" default="screen"
       doc="Where node output goes: screen or log."/>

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
