# enrol (rosrun sign_hand enrol): a new signer in a minute (issue 10 item 7). As a node it
# records a few seconds of each posture from hand_data_static and adapts the base model; with
# --recording it is an offline tool over a frame file (no ROS master). The adaptation itself
# is eval/enrolment.h.
sign_hand_add_node(enrol sign_hand_ros_params sign_hand_eval sign_hand_tool_cli)
