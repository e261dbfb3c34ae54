<?xml version="1.0"?>
<!-- Enrols a new signer (issue 10 item 7): prompts every posture of the base model at each
     position, records seconds_per_posture of it from a frame source, then adapts the model to
     the signer and writes it beside the base (config/models/<mode>_<set>.<name>.model). Every
     enrol parameter is in config/enrol.yaml; the prompts appear on this terminal.
       roslaunch sign_hand enrol.launch name:=p01 source:=leapc
       roslaunch sign_hand enrol.launch name:=p01 source:=simulator set:=digits seconds_per_posture:=2
     The shipped models are SVMs, whose files keep only support vectors: their training set
     (datasets/generated/, scripts/generate_datasets.sh) must be there, or give base_train:=.
     Ctrl-C keeps every accepted block; the same command resumes. -->
<launch>
  <arg name="name"
       doc="The signer (required): letters, digits, _ and -; names the recording and the adapted model."/>
  <arg name="mode" default="hri" doc="hri (a person signs) or rri (the robot hand)."/>
  <arg name="set" default="letters" doc="digits or letters: which shipped model to adapt."/>
  <arg name="model" default="$(find sign_hand)/config/models/$(arg mode)_$(arg set).model"
       doc="The base model file (not changed)."/>
  <arg name="file" default="$(env HOME)/sign_hand_recordings/$(arg name)_enrol_$(arg mode)_$(arg set).csv"
       doc="The recording to append to (the same command resumes it) and enrol from."/>
  <arg name="out" default=""
       doc="The adapted model; empty: beside the base, as model-without-.model.name.model."/>
  <arg name="base_train" default=""
       doc="SVM models: their training frame files, space separated; empty: the files the model's provenance names."/>
  <arg name="seconds_per_posture" default="5.0"
       doc="Seconds of each posture, spread over the positions."/>
  <arg name="labels" default=""
       doc="Postures to prompt, space separated; empty: every class of the model."/>
  <arg name="positions" default="centre up down left right"
       doc="The hand positions each posture is recorded at, space separated."/>
  <arg name="operator_start" default="false"
       doc="true = each block starts on /enrol/start; false = config/enrol.yaml's prepare_time after its prompt."/>
  <arg name="source" default="leapc"
       doc="Frame source: leapc (the device), replay (a bag or frame file) or simulator."/>
  <arg name="bag" default="" doc="Replay: a bag of sign_hand/HandFrame; give this or frame_file."/>
  <arg name="frame_file" default="" doc="Replay: a frame file; give this or bag."/>
  <arg name="rate" default="1.0" doc="Replay speed: 1 real time, 0 as fast as possible."/>
  <arg name="sim_seed" default="1" doc="Simulator: seed of the simulated signer."/>
  <arg name="sim_sequence" default="" doc="Simulator: labels to sign, space separated (empty = random)."/>
  <arg name="output" default="screen"
       doc="Where the frame source's output goes: screen or log (enrol always prints to screen)."/>

  <node name="leap_motion" pkg="sign_hand" type="leap_motion_node" output="$(arg output)">
    <rosparam command="load" file="$(find sign_hand)/config/leap_motion.yaml"/>
    <param name="source" value="$(arg source)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="frame_file" value="$(arg frame_file)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="sim_mode" value="$(arg mode)"/>
    <param name="sim_seed" value="$(arg sim_seed)"/>
    <param name="sim_sequence" value="$(arg sim_sequence)"/>
    <param name="publish_dynamic" value="false"/>
  </node>

  <node name="enrol" pkg="sign_hand" type="enrol" output="screen" required="true">
    <rosparam command="load" file="$(find sign_hand)/config/enrol.yaml"/>
    <param name="name" type="str" value="$(arg name)"/>
    <param name="model" type="str" value="$(arg model)"/>
    <param name="file" type="str" value="$(arg file)"/>
    <param name="out" type="str" value="$(arg out)"/>
    <param name="base_train" type="str" value="$(arg base_train)"/>
    <param name="seconds_per_posture" value="$(arg seconds_per_posture)"/>
    <param name="labels" type="str" value="$(arg labels)"/>
    <param name="positions" type="str" value="$(arg positions)"/>
    <param name="operator_start" value="$(arg operator_start)"/>
  </node>
</launch>
