# robot_joint_states parameters (private, ~). Loaded by launch/view_robot.launch.
#
# Topics: subscribes the motor nodes' ~commands_written (sign_hand/MotorCommand); publishes
# joint_states (sensor_msgs/JointState, radians) for robot_state_publisher. The URDF comes from
# ~robot_description_file, or (when that is "") the robot_description parameter the launch file
# sets from urdf/robot_hand.urdf.

robot_description_file: ""

# What the motor nodes wrote (robot B's commands; relative names, resolved in the node's namespace); remap to a servo emulator's ~received to
# show what the board decoded instead.
hand_topic: hand_motor_node/commands_written
wrist_topic: wrist_motor_node/commands_written

# Hz: the latest state is published again at this rate (and at once on every command), so an
# rviz started later still sees the hand. 0: only on commands.
publish_rate: 10.0

# The pose shown before the first command: an open hand (1 = open), wrist centred (0.5 = 0 deg).
initial_hand: [1.0, 1.0, 1.0, 1.0, 1.0]
initial_wrist: 0.5

# Ignore frames the board did not acknowledge (they may not have arrived). Frames written with
# the motors disabled are always ignored: without torque the servos do not move.
only_acknowledged: true
