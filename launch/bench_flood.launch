<?xml version="1.0"?>
<!-- The frame-flood benchmark (issue 15; tools/ros/bench_flood.cpp): classifier_node with the
     shipped parameters and models, and bench_flood publishing simulated HandFrames into it at
     `rate` for `seconds`; bench_flood prints the rate handled, the frames lost (the node's own
     frame-id gap counts) and the node's memory, and ends the launch. Not a test. -->
<launch>
  <arg name="rate" default="1200"
       doc="Frames per second published on both frame topics (the Leap runs at 60-120 Hz)."/>
  <arg name="seconds" default="20"
       doc="How long the flood lasts, s."/>
  <arg name="gestures" default="true"
       doc="Also run the gesture path (ND-DTW spotting on /hand_data_dynamic, gestures.model), as the mixed demo does."/>
  <arg name="model" default="$(find sign_hand)/config/models/hri_digits.model"
       doc="The classifier's posture model."/>
  <arg name="gesture_model" default="$(find sign_hand)/config/models/gestures.model"
       doc="The gesture model used when gestures is true."/>

  <node name="classifier" pkg="sign_hand" type="classifier_node" output="log">
    <rosparam command="load" file="$(find sign_hand)/config/classifier.yaml"/>
    <param name="model_path" value="$(arg model)"/>
    <param if="$(arg gestures)" name="gesture_model_path" value="$(arg gesture_model)"/>
    <param name="verbose" value="false"/>
    <!-- the benchmark reads the node's counts from its status lines -->
    <param name="status_period" value="0.5"/>
  </node>
  <node name="bench_flood" pkg="sign_hand" type="bench_flood" output="screen" required="true">
    <param name="rate" value="$(arg rate)"/>
    <param name="seconds" value="$(arg seconds)"/>
  </node>
</launch>
