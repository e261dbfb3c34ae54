<?xml version="1.0"?>
<!-- The demo: a bundled recording through the whole graph to two emulated servo boards, one
     line per recognised posture, a summary at the end, then the launch ends by itself.
       roslaunch sign_hand replay.launch                  (datasets/demo_hri_digits.bag)
       roslaunch sign_hand replay.launch mode:=rri set:=letters   (datasets/demo_rri_letters.bag)
       roslaunch sign_hand replay.launch gestures:=true   (datasets/demo_hri_mixed.bag: postures and gestures)
       roslaunch sign_hand replay.launch bag:=my.bag rate:=2
       roslaunch sign_hand replay.launch source:=simulator   (a simulated signer, forever) -->
<launch>
  <arg name="mode" default="hri"
       doc="hri or rri: picks the bundled bag and the model."/>
  <arg name="set" default="digits"
       doc="digits or letters: picks the bundled bag and the model."/>
  <arg name="gestures" default="false"
       doc="Spot the dynamic gestures too (config/models/gestures.model); the default recording is then the mixed one: digits and the ten gestures, pauses and meaningless movement."/>
  <arg name="source" default="replay"
       doc="replay (a recording, then the launch ends) or simulator (a simulated signer, forever)."/>
  <arg name="bag" default="$(eval find('sign_hand') + '/datasets/demo_' + arg('mode') + '_' + ('mixed' if arg('gestures') else arg('set')) + '.bag')"
       doc="The recording to replay (default: datasets/demo_&lt;mode&gt;_&lt;set or mixed&gt;.bag)."/>
  <arg name="rate" default="1.0"
       doc="Replay speed: 1 = real time, 0 = as fast as possible."/>
  <arg name="model" default="$(find sign_hand)/config/models/$(arg mode)_$(arg set).model"
       doc="The classifier's model file."/>
  <arg name="summary_file" default=""
       doc="Also write the summary to this file (empty = none)."/>
  <arg name="hand_link" default="/tmp/$(anon sign_hand_servo_hand)"
       doc="Where the emulated hand board links its pty (scripts/demo.sh: in the run's own directory); by default a name unique to this launch."/>
  <arg name="wrist_link" default="/tmp/$(anon sign_hand_servo_wrist)"
       doc="Where the emulated wrist board links its pty; by default a name unique to this launch."/>

  <include file="$(find sign_hand)/launch/pipeline.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="set" value="$(arg set)"/>
    <arg name="source" value="$(arg source)"/>
    <arg name="bag" value="$(arg bag)" if="$(eval source == 'replay')"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="gestures" value="$(arg gestures)"/>
    <arg name="emulate" value="true"/>
    <arg name="hand_link" value="$(arg hand_link)"/>
    <arg name="wrist_link" value="$(arg wrist_link)"/>
    <arg name="monitor" value="$(eval source == 'replay')"/>
    <arg name="summary_file" value="$(arg summary_file)"/>
    <arg name="output" value="log"/>
  </include>
</launch>
