# leap_frame_publisher parameters (private, ~): the Leap device's mounting pose in TF (latched
# static transforms on /tf_static). Loaded by launch/pipeline.launch; its arguments parent_frame,
# frame_id, leap_xyz and leap_rpy override these.
#
# Axes. The Leap frame (frame_id, stamped on every HandFrame) has its origin on the device's top
# centre, x to the user's right, y up, z toward the user (right-handed; metres in the messages,
# the SDK's millimetres converted once in the LeapC source). That is not REP 103's body
# convention, so the mounting pose is that of a REP 103-aligned device frame (rep103_frame:
# x away from the user, y to the user's left, z up) in the parent: all zeros = the device flat on
# the parent's origin, looking up, the user on the parent's -x side.
parent_frame: world                # the frame the device is mounted in (world, or the robot's base)
frame_id: leap_hands               # the Leap frame: leap_motion's ~frame_id
rep103_frame: leap_hands_rep103    # the REP 103-aligned device frame, child of frame_id; "" = none
xyz: "0 0 0"                       # m: the device's origin in parent_frame
rpy: "0 0 0"                       # rad, roll pitch yaw (fixed X, Y, Z axes, as in URDF) of rep103_frame in parent_frame
