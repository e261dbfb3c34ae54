<?xml version="1.0"?>
<!-- Records training samples (thesis 4.1 static postures, 5.1-5.2 dynamic gestures) from a
     frame source into a frame file the training tools read. Every recorder parameter is in
     config/recorder.yaml; the prompts and progress appear on this terminal.
       roslaunch sign_hand record.launch subject:=p01 source:=leapc
       roslaunch sign_hand record.launch subject:=p01 source:=simulator labels:="1 2 3" positions:=centre
       roslaunch sign_hand record.launch subject:=p01 mode:=dynamic source:=leapc
         (then, per sample: rostopic pub -1 /recorder/start std_msgs/Empty)
       roslaunch sign_hand record.launch subject:=p01 source:=replay bag:=datasets/demo_hri_digits.bag
     Ctrl-C at any time keeps every accepted sample; the same command resumes. -->
<launch>
  <arg name="mode" default="static"
       doc="static (postures, thesis 4.1) or dynamic (gestures, thesis 5.1-5.2)."/>
  <arg name="subject"
       doc="Who signs (required); names the default file and is written into every row."/>
  <arg name="file" default="$(env HOME)/sign_hand_recordings/$(arg subject)_$(arg mode).csv"
       doc="The frame file to append to (the same command resumes it)."/>
  <arg name="labels" default="0 1 2 3 4 5 6 7 8 9"
       doc="Static: the postures to record, space separated."/>
  <arg name="positions" default="centre up down left right"
       doc="Static: the hand positions each posture is recorded at, space separated."/>
  <arg name="frames_per_position" default="240"
       doc="Static: frames kept per posture and position."/>
  <arg name="operator_start" default="false"
       doc="Static: true = each block starts on /recorder/start; false = config/recorder.yaml's prepare_time after its prompt."/>
  <arg name="gestures" default="grab click one four come no good ok L love"
       doc="Dynamic: the gestures to record, space separated."/>
  <arg name="samples_per_gesture" default="10"
       doc="Dynamic: samples recorded per gesture."/>
  <arg name="source" default="leapc"
       doc="Frame source: leapc (the device), replay (a bag or frame file) or simulator."/>
  <arg name="bag" default=""
       doc="Replay: a bag of sign_hand/HandFrame; give this or frame_file."/>
  <arg name="frame_file" default=""
       doc="Replay: a frame file; give this or bag."/>
  <arg name="rate" default="1.0"
       doc="Replay speed: 1 real time, 0 as fast as possible."/>
  <arg name="sim_mode" default="hri"
       doc="Simulator: hri (a person) or rri (the robot hand)."/>
  <arg name="sim_seed" default="1"
       doc="Simulator: seed of the simulated signer."/>
  <arg name="sim_sequence" default=""
       doc="Simulator: labels to sign, space separated (empty = random)."/>
  <arg name="wait_for_subscribers" default="$(eval 1 if source == 'replay' and mode == 'static' else 0)"
       doc="Replay: nodes that must subscribe before playing (1 for static replays: the recorder)."/>
  <arg name="start_delay" default="1.0"
       doc="Replay and simulator: seconds to wait before the first frame."/>
  <arg name="output" default="screen"
       doc="Where the frame source's output goes: screen or log (the recorder always prints to screen)."/>

  <node name="leap_motion" pkg="sign_hand" type="leap_motion_node" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/leap_motion.yaml"/>
    <param name="source" value="$(arg source)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="frame_file" value="$(arg frame_file)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="sim_mode" value="$(arg sim_mode)"/>
    <param name="sim_seed" value="$(arg sim_seed)"/>
    <param name="sim_sequence" value="$(arg sim_sequence)"/>
    <!-- The dynamic recorder reads /hand_data_dynamic. -->
    <param name="publish_dynamic" value="$(eval mode == 'dynamic')"/>
    <param name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
  </node>

  <node name="recorder" pkg="sign_hand" type="recorder" output="screen" required="true">
    <rosparam command="load" file="$(find sign_hand)/config/recorder.yaml"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="subject" type="str" value="$(arg subject)"/>
    <param name="file" type="str" value="$(arg file)"/>
    <param name="labels" type="str" value="$(arg labels)"/>
    <param name="positions" type="str" value="$(arg positions)"/>
    <param name="frames_per_position" value="$(arg frames_per_position)"/>
    <param name="operator_start" value="$(arg operator_start)"/>
    <param name="gestures" type="str" value="$(arg gestures)"/>
    <param name="samples_per_gesture" value="$(arg samples_per_gesture)"/>
  </node>
</launch>
