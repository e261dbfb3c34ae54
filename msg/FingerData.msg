# One tracked finger, in the frame of the enclosing HandFrame (the Leap device frame: x right,
# y up, z toward the user; see HandFrame.msg), SI units. The Leap SDK reports millimetres;
# leap_motion_node converts once, at the source.
uint8 THUMB=0
uint8 INDEX=1
uint8 MIDDLE=2
uint8 RING=3
uint8 PINKY=4
uint8 type                # THUMB..PINKY

float32[3] tip_position   # m   (LeapC: bones[3].next_joint)
float32[3] tip_velocity   # m/s
float32[3] direction      # unit vector along the distal phalanx, DIP -> tip
bool is_extended          # the SDK's own extended/curled estimate

# Bone joints, m, 5 joints x (x, y, z), from the wrist outwards:
#   0 carpal (metacarpal base), 1 MCP, 2 PIP, 3 DIP, 4 tip.
# The thumb has a zero-length metacarpal, so its joints 0 and 1 coincide (as in the Leap SDK).
float32[15] joints
