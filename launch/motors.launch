<?xml version="1.0"?>
<!-- The actuation end of the pipeline: hand_motor_node and wrist_motor_node, each driving one
     servo board over USB serial (docs/serial_protocol.md), and with emulate:=true two
     servo_emulator nodes standing in for the boards on pseudo-terminals.

     Topic names are relative (push the nodes into a namespace with <group ns> or ROS_NAMESPACE);
     each motor node also offers ~enable (std_srvs/SetBool), /diagnostics and dynamic_reconfigure
     ~trajectory_rate. Include it from a pipeline launch file, or run it alone and publish by hand:
       roslaunch sign_hand motors.launch emulate:=true
       rostopic pub -1 /position_hand sign_hand/Prediction '{label: "1"}'
       rostopic pub -1 /position_wrist sign_hand/Prediction '{label: "C"}'
       rostopic pub -1 /position_wrist sign_hand/Prediction '{label: "no", kind: 1}'
       rostopic pub -1 /enable_motors_hand std_msgs/Bool false
       rosservice call /hand_motor_node/enable true
-->
<launch>
  <arg name="emulate" default="false"
       doc="Start two servo emulators and point the nodes at them instead of the real ports."/>
  <arg name="hand_port" default="/dev/ttyACM0"
       doc="Serial device of the real hand board (used unless emulate)."/>
  <arg name="wrist_port" default="/dev/ttyACM1"
       doc="Serial device of the real wrist board (used unless emulate)."/>
  <arg name="hand_link" default="/tmp/$(anon sign_hand_servo_hand)"
       doc="Where the hand emulator links its pty slave (used when emulate); unique per graph when several emulated graphs share a machine."/>
  <arg name="wrist_link" default="/tmp/$(anon sign_hand_servo_wrist)"
       doc="Where the wrist emulator links its pty slave (used when emulate); unique per graph when several emulated graphs share a machine."/>
  <arg name="baud_rate" default="115200"
       doc="Serial baud rate of both boards."/>
  <arg name="enabled_on_start" default="true"
       doc="Torque on at start-up; /enable_motors_hand and /enable_motors_wrist switch it later."/>
  <arg name="emulator_fail_after" default="0"
       doc="Emulator fault injection: hang up after this many frames (0 = never)."/>
  <arg name="emulator_recreate_after" default="1.0"
       doc="Emulator fault injection: seconds after a hang-up until the emulator returns on a new pty (exercises the reconnect path)."/>
  <arg name="robot_description_file" default="$(find sign_hand)/urdf/robot_hand.urdf"
       doc="The robot hand's URDF; the motor nodes clamp commands into its joint limits."/>
  <arg name="poses_file" default="$(find sign_hand)/config/poses.yaml"
       doc="The pose table the nodes read, label -> targets (config/poses.yaml's format)."/>
  <arg name="trajectories_file" default="$(find sign_hand)/config/trajectories.yaml"
       doc="The gesture trajectories the nodes read (config/trajectories.yaml's format)."/>
  <arg name="output" default="screen"
       doc="Where node output goes: screen or log."/>

  <group if="$(arg emulate)">
    <node name="hand_servo_emulator" pkg="sign_hand" type="servo_emulator" output="$(arg output)">
      <param name="kind" value="hand"/>
      <param name="link" value="$(arg hand_link)"/>
      <param name="fail_after" value="$(arg emulator_fail_after)"/>
      <param name="recreate_after" value="$(arg emulator_recreate_after)"/>
    </node>
    <node name="wrist_servo_emulator" pkg="sign_hand" type="servo_emulator" output="$(arg output)">
      <param name="kind" value="wrist"/>
      <param name="link" value="$(arg wrist_link)"/>
      <param name="fail_after" value="$(arg emulator_fail_after)"/>
      <param name="recreate_after" value="$(arg emulator_recreate_after)"/>
    </node>
  </group>

  <!-- Parameters: config/*_motor.yaml first, then the arguments above override them. -->
  <node name="hand_motor_node" pkg="sign_hand" type="hand_motor_node" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/hand_motor.yaml"/>
    <param name="poses_file" value="$(arg poses_file)"/>
    <param name="trajectories_file" value="$(arg trajectories_file)"/>
    <param name="port" value="$(arg hand_port)" unless="$(arg emulate)"/>
    <param name="port" value="$(arg hand_link)" if="$(arg emulate)"/>
    <param name="baud_rate" value="$(arg baud_rate)"/>
    <param name="enabled_on_start" value="$(arg enabled_on_start)"/>
    <param name="robot_description_file" value="$(arg robot_description_file)"/>
  </node>
  <node name="wrist_motor_node" pkg="sign_hand" type="wrist_motor_node" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/wrist_motor.yaml"/>
    <param name="poses_file" value="$(arg poses_file)"/>
    <param name="trajectories_file" value="$(arg trajectories_file)"/>
    <param name="port" value="$(arg wrist_port)" unless="$(arg emulate)"/>
    <param name="port" value="$(arg wrist_link)" if="$(arg emulate)"/>
    <param name="baud_rate" value="$(arg baud_rate)"/>
    <param name="enabled_on_start" value="$(arg enabled_on_start)"/>
    <param name="robot_description_file" value="$(arg robot_description_file)"/>
  </node>
</launch>
