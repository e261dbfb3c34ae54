# hand_markers parameters (private, ~): the tracked hand as rviz markers
# (visualization_msgs/MarkerArray on hand_markers, in the HandFrame's frame, leap_hands).
# Loaded by launch/pipeline.launch when markers:=true. Colours: red = the last prediction
# (within `recent`) was rejected, blue = it was recognised, orange = the hand is moving, green =
# valid and still, grey = no hand.
max_rate: 15.0       # Hz: at most this many marker sets a second (the newest frame), whatever the frame rate
moving_speed: 0.010  # m/s: a palm or fingertip this fast is moving (classifier.yaml's static_max_speed)
recent: 1.0          # s a prediction colours the hand after it came
joint_size: 0.008    # m, diameter of a joint sphere (the palm's is 2.5 times it; bones 0.4 times)
