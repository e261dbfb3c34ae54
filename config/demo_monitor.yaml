# demo_monitor parameters (private namespace ~): prints the demo's per-posture lines and summary.
# Topic names are relative: resolved in the node's namespace, so the graph runs under any.
hand_commands_topic: hand_motor_node/commands_written    # what hand_motor_node wrote to the serial port
wrist_commands_topic: wrist_motor_node/commands_written  # what wrist_motor_node wrote
done_topic: leap_motion/replay_done                 # latched true when the recording has been played
drain_time: 1.5       # s to wait after the end of the recording before the summary
line_timeout: 0.5     # s to wait for both motor commands before printing a posture's line anyway
gesture_line_delay: 6.0  # s after a gesture report before its line, so the trajectory has played
summary_file: ""      # also write the summary here (tests read it)
exit_when_done: true  # shut the launch down after the summary
