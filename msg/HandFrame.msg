# One Leap Motion tracking frame of one hand, as published on hand_data_static and
# hand_data_dynamic (relative to leap_motion_node's namespace).
#
# Frame (header.frame_id, default "leap_hands"): the Leap device frame. Right-handed, origin at
# the centre of the device's top surface, +y up out of the device, +z toward the user, +x to the
# user's right. The thesis mounts the device facing the signer, so a hand held "up, palm to the
# camera" has hand_direction ~ -z and palm_normal ~ -y in this frame.
# Units: metres, metres per second, unit vectors (SI, as REP 103 asks). The axes are the Leap's
# (x right, y up, z toward the user), NOT REP 103's body axes (x forward, y left, z up):
# leap_frame_publisher puts this frame into TF under the robot's world or base, and publishes the
# REP 103-aligned child <frame_id>_rep103 (x away from the user, y to the user's left, z up).
# The SDK's millimetres are converted at the source (leap_motion_node), nowhere else.
Header header             # stamp: the tracking time of the frame. Live: the LeapC frame timestamp
                          # mapped to ROS time (so latency figures include the tracking service's
                          # own delay); replay/simulator: when the node publishes it, paced.

int64 leap_frame_id       # the device's tracking frame counter. Increases while the device streams,
                          # but may reset to a lower value when streaming restarts (device re-plugged,
                          # service restarted). Replays renumber it to increase across loops. The
                          # invalid frames published while no device streams repeat the last id.
bool valid                # false: no usable hand. Either the device saw no (preferred) hand, or no
                          # device streams at all (then leap_motion/status is not "tracking")

uint8 SIDE_UNKNOWN=0
uint8 SIDE_LEFT=1
uint8 SIDE_RIGHT=2
uint8 hand_side
uint8 hands_in_view       # number of hands the device saw; only the first is carried here
float32 confidence        # SDK tracking confidence, 0..1. Gemini (SDK 5.x) always reports 1.0 (the
                          # SDK documents it as unused); recordings and the simulator vary it

float32[3] palm_position  # m
float32[3] palm_velocity  # m/s
float32[3] palm_normal    # unit vector out of the palm
float32[3] hand_direction # unit vector, palm centre -> fingers

FingerData[5] fingers     # thumb, index, middle, ring, pinky (FingerData.type gives which)
