# wrist_motor_node parameters (private, ~). Loaded by launch/motors.launch; the launch file's
# arguments (port, baud_rate, enabled_on_start) override the values here.
#
# Topics (relative names: resolved in the node's namespace, remappable): subscribes
# position_wrist (sign_hand/Prediction) and enable_motors_wrist (std_msgs/Bool, the thesis' switch);
# service ~enable (std_srvs/SetBool: answers with the torque state the board acknowledged);
# /diagnostics "wrist_motor_node: board" (ERROR while the port is gone, WARN while the board is
# silent or gives frames up; the link's counters and latency); dynamic_reconfigure
# ~trajectory_rate (cfg/Motor.cfg); rosconsole logger ros.sign_hand.motor; publishes ~commands_written (sign_hand/MotorCommand), one message per
# wrist-target frame written to the board. The pose table comes from config/poses.yaml
# (~poses_file, its `wrist:` map), gesture trajectories from config/trajectories.yaml
# (~trajectories_file). Protocol and timing: docs/serial_protocol.md.

# Serial device of the wrist's servo microcontroller. A symlink is fine and preferred on the lab
# PC (/dev/serial/by-id/... survives re-plugging into another USB port); it is resolved again at
# every reconnect. The servo emulator's default is /tmp/sign_hand_servo_wrist.
port: /dev/ttyACM1

# Line rate, 8N1. One of 9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000,
# 921600, 1000000 ... 4000000; anything else is refused with an error at open. A native-USB
# (CDC-ACM) board ignores it; a USB-serial bridge does not. At 115200 a 9-byte wrist frame
# plus its 9-byte ACK take ~1.6 ms on the wire.
baud_rate: 115200

# Seconds to wait for the board's ACK before retransmitting. Well above the round trip
# (~1.6 ms on the wire plus the USB polling interval and the firmware's loop), well below
# a posture's duration.
ack_timeout: 0.1

# Retransmissions after the first attempt when no ACK comes (or the board reports a bad CRC).
# After the last one the frame is given up (counted, reported with acknowledged=false) and the
# link probes the board with pings until it answers, then re-sends the current target.
retries: 3

# Seconds for one frame to leave the port. Only a board that stopped reading its USB endpoint
# fills the output queue this long.
write_timeout: 0.1

# Seconds before the first attempt to reopen a missing or vanished port; doubles after each
# failure up to reconnect_period_max. The node keeps running (and keeps the latest target)
# while the port is absent.
reconnect_period: 0.5
reconnect_period_max: 5.0

# Seconds of idle link before a ping frame; pings notice a dead or reset board between
# postures. 0 turns them off (a vanished USB device is still noticed at once).
heartbeat_period: 1.0

# Torque state sent to the board at start-up and after every reconnect, until a message on
# enable_motors_wrist or ~enable changes it. While disabled, targets are remembered, not sent; the latest
# goes out when the motors are enabled again.
enabled_on_start: true

# Seconds between status lines (connection, counters) in the log; 0 turns them off. A summary
# is printed at shutdown regardless.
status_period: 10.0

# Seconds between /diagnostics updates (read by diagnostic_updater).
diagnostic_period: 1.0

# Samples per second of a dynamic gesture's trajectory (config/trajectories.yaml,
# ~trajectories_file): each is one target command to the link, whose latest-wins mailbox drops a
# sample the board has not taken yet (counted as superseded). At 115200 baud one round trip is
# a few ms, so 50 Hz leaves the link mostly idle; must be > 0. See docs/motor_trajectories.md.
trajectory_rate: 50.0

# The robot hand's URDF, whose joint limits bound the commands (urdf/robot_hand.urdf; set to
# $(find sign_hand)/urdf/robot_hand.urdf by launch/motors.launch). The wrist's 0..1 command
# spans its joint's <limit>; a <safety_controller> soft limit narrows what may be sent, and
# commands outside it are clamped (counted in the summary). "" reads the URDF from the
# robot_description parameter instead; with neither, commands are kept in [0,1] only.
robot_description_file: ""

# The pose table (label -> targets) and the gesture trajectories, YAML files read with yaml-cpp
# by the same reader as the simulator's (actuate/pose_file.h, actuate/trajectory_file.h); this
# node uses their `wrist:` entries. "" is the package's config/poses.yaml and
# config/trajectories.yaml (launch/motors.launch passes them explicitly). A file that cannot be
# read, or holds a non-finite or out-of-range value or a wrong shape, stops the node at
# start-up with an error naming file:line:column and the key.
poses_file: ""
trajectories_file: ""
