<?xml version="1.0"?>
<!-- The whole graph of thesis Fig. 3.6: leap_motion -> classifier -> hand/wrist motors -> servo
     boards. Included by replay.launch (the demo), lab.launch (the device and real boards) and
     the rostests; each argument below is documented where it is declared. -->
<launch>
  <arg name="mode" default="hri"
       doc="Posture set and model: hri (a human signs; digits 0-9, A B C F I L U X Y) or rri (a robot hand signs; digits 0-9, A C I L X Y)."/>
  <arg name="set" default="digits"
       doc="Which postures the model knows (thesis Tables 4.5-4.16): digits, letters, or all (ASL's B/4 and F/9 are then near-identical handshapes)."/>
  <arg name="source" default="replay"
       doc="Frame source: leapc (device), replay (bag or frame_file) or simulator."/>
  <arg name="bag" default=""
       doc="Replay: a bag of sign_hand/HandFrame (and /ground_truth); give this or frame_file."/>
  <arg name="frame_file" default=""
       doc="Replay: a frame file (CSV); give this or bag."/>
  <arg name="rate" default="1.0"
       doc="Replay speed: 1 real time, 2 twice as fast, 0 as fast as possible."/>
  <arg name="loop" default="false"
       doc="Replay: start again at the end."/>
  <arg name="sim_seed" default="1"
       doc="Simulator: seed of the simulated signer."/>
  <arg name="sim_sequence" default=""
       doc="Simulator: labels to sign, space separated (empty = random, forever)."/>
  <arg name="model" default="$(find sign_hand)/config/models/$(arg mode)_$(arg set).model"
       doc="The classifier's model file (config/models/&lt;mode&gt;_&lt;set&gt;.model by default)."/>
  <arg name="gestures" default="false"
       doc="Spot dynamic gestures on /hand_data_dynamic with gesture_model (postures then count after config/classifier.yaml's posture_hold of stillness unless the motion before them was a gesture's)."/>
  <arg name="gesture_model" default="$(find sign_hand)/config/models/gestures.model"
       doc="The ND-DTW gesture model used when gestures is true."/>
  <arg name="emulate" default="true"
       doc="Servo boards emulated on ptys (true) or the serial devices hand_port and wrist_port (false)."/>
  <arg name="hand_port" default="/dev/ttyACM0"
       doc="Serial device of the hand board (used unless emulate)."/>
  <arg name="wrist_port" default="/dev/ttyACM1"
       doc="Serial device of the wrist board (used unless emulate)."/>
  <arg name="hand_link" default="/tmp/$(anon sign_hand_servo_hand)"
       doc="Where the emulated hand board links its pty (used when emulate); by default a name unique to this launch, so graphs on one machine never share a board."/>
  <arg name="wrist_link" default="/tmp/$(anon sign_hand_servo_wrist)"
       doc="Where the emulated wrist board links its pty (used when emulate); by default a name unique to this launch."/>
  <arg name="enabled_on_start" default="true"
       doc="Motors torqued at start-up; /enable_motors_hand and /enable_motors_wrist switch them later."/>
  <arg name="monitor" default="false"
       doc="Run the demo monitor: per-posture lines and the summary; it ends the launch when the recording has been played (required)."/>
  <arg name="summary_file" default=""
       doc="Demo monitor: also write the summary to this file (empty = none)."/>
  <arg name="wait_for_subscribers" default="1"
       doc="Replay: number of nodes (the classifier) that must subscribe before a recording starts."/>
  <arg name="start_delay" default="1.0"
       doc="Replay and simulator: seconds to wait before the first frame."/>
  <arg name="output" default="screen"
       doc="Where node output goes: screen or log."/>
  <arg name="tf" default="true"
       doc="Publish the Leap device's mounting pose in TF (leap_frame_publisher, config/leap_frame.yaml)."/>
  <arg name="parent_frame" default="world"
       doc="TF: the frame the Leap is mounted in (world, or the robot's base)."/>
  <arg name="frame_id" default="leap_hands"
       doc="TF: the Leap device frame stamped on every HandFrame (x right, y up, z toward the user); unique per hand when several graphs share a TF tree."/>
  <arg name="leap_xyz" default="0 0 0"
       doc="TF: the device's origin in parent_frame, 'x y z' in m."/>
  <arg name="leap_rpy" default="0 0 0"
       doc="TF: 'roll pitch yaw' in rad of the device's REP 103-aligned frame (x away from the user, y to the user's left, z up) in parent_frame; 0 0 0 = flat, looking up, the user on the parent's -x side."/>
  <arg name="markers" default="false"
       doc="Publish the tracked hand as visualization_msgs/MarkerArray on hand_markers (hand_markers node, config/hand_markers.yaml) for rviz."/>

  <node name="leap_motion" pkg="sign_hand" type="leap_motion_node" output="$(arg output)" required="false">
    <rosparam command="load" file="$(find sign_hand)/config/leap_motion.yaml"/>
    <param name="source" value="$(arg source)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="frame_file" value="$(arg frame_file)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="loop" value="$(arg loop)"/>
    <param name="sim_mode" value="$(arg mode)"/>
    <param name="sim_seed" value="$(arg sim_seed)"/>
    <param name="sim_sequence" value="$(arg sim_sequence)"/>
    <param name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
  </node>

  <node if="$(arg markers)" name="hand_markers" pkg="sign_hand" type="hand_markers" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/hand_markers.yaml"/>
  </node>

  <node if="$(arg tf)" name="leap_frame" pkg="sign_hand" type="leap_frame_publisher" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/leap_frame.yaml"/>
    <param name="parent_frame" value="$(arg parent_frame)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="rep103_frame" value="$(arg frame_id)_rep103"/>
    <param name="xyz" type="str" value="$(arg leap_xyz)"/>
    <param name="rpy" type="str" value="$(arg leap_rpy)"/>
  </node>

  <node name="classifier" pkg="sign_hand" type="classifier_node" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/classifier.yaml"/>
    <param name="model_path" value="$(arg model)"/>
    <param if="$(arg gestures)" name="gesture_model_path" value="$(arg gesture_model)"/>
  </node>

  <include file="$(find sign_hand)/launch/motors.launch">
    <arg name="emulate" value="$(arg emulate)"/>
    <arg name="hand_port" value="$(arg hand_port)"/>
    <arg name="wrist_port" value="$(arg wrist_port)"/>
    <arg name="hand_link" value="$(arg hand_link)"/>
    <arg name="wrist_link" value="$(arg wrist_link)"/>
    <arg name="enabled_on_start" value="$(arg enabled_on_start)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node if="$(arg monitor)" name="demo_monitor" pkg="sign_hand" type="demo_monitor" output="screen" required="true">
    <rosparam command="load" file="$(find sign_hand)/config/demo_monitor.yaml"/>
    <param name="summary_file" value="$(arg summary_file)"/>
  </node>
</launch>
