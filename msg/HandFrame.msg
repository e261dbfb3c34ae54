# One Leap Motion tracking frame of one hand, as published on /hand_data_static and
# /hand_data_dynamic.
#
# Frame (header.frame_id, default "leap_hands"): the Leap device frame. Right-handed, origin at
# the centre of the device's top surface, +y up out of the device, +z toward the user, +x to the
# user's right. The thesis mounts the device facing the signer, so a hand held "up, palm to the
# camera" has hand_direction ~ -z and palm_normal ~ -y in this frame.
# Units: metres, metres per second, unit vectors (REP 103). The SDK's millimetres are converted
# at the source (leap_motion_node), nowhere else.
Header header             # stamp: acquisition time of the frame (Leap clock mapped to ROS time)

int64 leap_frame_id       # the device's frame counter; strictly increasing within a session
bool valid                # false: the device produced a frame but no usable hand in it

uint8 SIDE_UNKNOWN=0
uint8 SIDE_LEFT=1
uint8 SIDE_RIGHT=2
uint8 hand_side
uint8 hands_in_view       # number of hands the device saw; only the first is carried here
float32 confidence        # SDK tracking confidence, 0..1

float32[3] palm_position  # m
float32[3] palm_velocity  # m/s
float32[3] palm_normal    # unit vector out of the palm
float32[3] hand_direction # unit vector, palm centre -> fingers

FingerData[5] fingers     # thumb, index, middle, ring, pinky (FingerData.type gives which)
