<?xml version="1.0"?>
<!-- The whole graph against the real servo-board firmware: two firmware_board nodes run the
     hand and wrist images (firmware/, built with the package) on emulated ATmega328Ps (simavr),
     their UARTs on ptys where the motor nodes expect the boards; the pins' pulses are published
     on /hand_board/pulses and /wrist_board/pulses (sign_hand/ServoPulses).
       roslaunch sign_hand firmware_in_the_loop.launch
       rostopic echo /hand_board/pulses/width_us
       rostopic pub -1 /hand_board/reset std_msgs/Empty      (fault injection: reset button) -->
<launch>
  <!-- Posture set and recording, as in replay.launch. -->
  <arg name="mode" default="hri" doc="hri (a person signs) or rri (robot A signs)"/>
  <arg name="set" default="digits" doc="digits or letters: the posture set and model"/>
  <arg name="bag" default="$(find sign_hand)/datasets/demo_$(arg mode)_$(arg set).bag" doc="the recording to replay"/>
  <arg name="rate" default="1.0" doc="replay speed (1 = real time)"/>
  <arg name="hand_link" default="/tmp/sign_hand_firmware_hand" doc="where the hand board's pty is linked"/>
  <arg name="wrist_link" default="/tmp/sign_hand_firmware_wrist" doc="where the wrist board's pty is linked"/>
  <node name="hand_board" pkg="sign_hand" type="firmware_board" output="screen">
    <param name="kind" value="hand"/>
    <param name="link" value="$(arg hand_link)"/>
  </node>
  <node name="wrist_board" pkg="sign_hand" type="firmware_board" output="screen">
    <param name="kind" value="wrist"/>
    <param name="link" value="$(arg wrist_link)"/>
  </node>
  <include file="$(find sign_hand)/launch/pipeline.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="set" value="$(arg set)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="emulate" value="false"/>
    <arg name="hand_port" value="$(arg hand_link)"/>
    <arg name="wrist_port" value="$(arg wrist_link)"/>
    <arg name="monitor" value="true"/>
    <arg name="start_delay" value="3.0"/>
    <arg name="output" value="log"/>
  </include>
</launch>
