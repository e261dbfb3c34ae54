# Pose table: what the robot hand shows for each recognised label (thesis 3.2 and 4.1).
#
# Read with yaml-cpp (actuate/pose_file.h) by the motor nodes (~poses_file, passed by
# launch/motors.launch) and by the simulator's robot A; hand_motor_node uses `hand`,
# wrist_motor_node `wrist`. Labels are the classifier's class names, read as text: quoted or
# not, `1:` is the label "1". A value that is not a finite number in [0,1], a wrong count or a
# label given twice stops the reader with file:line:column and the key.
# A label missing here is counted and warned about by the node, and moves nothing.
#
# hand:  five tendon targets, thumb, index, middle, ring, pinky; 0 = fully closed (tendon
#        pulled), 1 = fully open.
# wrist: roll about the forearm axis; 0 = -45 deg, 0.5 = 0 deg (palm to the observer),
#        1 = +45 deg, the mechanical limits of the thesis' wrist servo (3.1.1).
#
# The thesis' worked example (3.2): class "1" -> hand [0, 1, 0, 0, 0], wrist 0.5.
#
# One tendon per finger curls the whole finger, so ASL details below that level (thumb across
# the palm vs. beside the fist, fingers crossed or spread, a hooked tip) cannot be shown. The
# thesis lists which ASL letters the robot hand cannot tell apart (4.1.1); those that share a
# row here say so. Postures: HRI = the human-robot set (digits 0-9, A B C F I L U X Y), RRI =
# the robot-robot subset (digits 0-9, A C I L X Y). Every RRI label is also an HRI label.
#
# Half-closed values (0.4-0.5) are for the curved "O"/"C" shapes; tune them on the real hand,
# where tendon slack makes 0.5 look more open than half.

hand:
  #        thumb index middle ring pinky
  "0": [0.40, 0.45, 0.45, 0.45, 0.45]  # all half closed, thumb tip meets the fingers: a circle ("O")
  "1": [0.0, 1.0, 0.0, 0.0, 0.0]       # index up (thesis example)
  "2": [0.0, 1.0, 1.0, 0.0, 0.0]       # index + middle (also U, V, K, H on this hand)
  "3": [1.0, 1.0, 1.0, 0.0, 0.0]       # thumb + index + middle (ASL 3)
  "4": [0.0, 1.0, 1.0, 1.0, 1.0]       # four fingers, thumb folded (also B)
  "5": [1.0, 1.0, 1.0, 1.0, 1.0]       # open hand
  "6": [0.0, 1.0, 1.0, 1.0, 0.0]       # thumb meets pinky; the robot cannot touch them (4.1)
  "7": [0.0, 1.0, 1.0, 0.0, 1.0]       # thumb meets ring
  "8": [0.0, 1.0, 0.0, 1.0, 1.0]       # thumb meets middle
  "9": [0.0, 0.0, 1.0, 1.0, 1.0]       # thumb meets index (also F)
  "A": [0.0, 0.0, 0.0, 0.0, 0.0]       # fist; ASL's thumb beside the fist is "closed" here
  "B": [0.0, 1.0, 1.0, 1.0, 1.0]       # flat hand, thumb across the palm (= 4, thesis 4.1.1)
  "C": [0.50, 0.50, 0.50, 0.50, 0.50]  # curved hand, all half closed; wrist +45 deg
  "F": [0.0, 0.0, 1.0, 1.0, 1.0]       # thumb and index form a circle (= 9, thesis 4.1.1)
  "I": [0.0, 0.0, 0.0, 0.0, 1.0]       # pinky up
  "L": [1.0, 1.0, 0.0, 0.0, 0.0]       # thumb + index at a right angle
  "U": [0.0, 1.0, 1.0, 0.0, 0.0]       # index + middle together (= 2: the hand cannot spread)
  "X": [0.0, 0.50, 0.0, 0.0, 0.0]      # hooked index: half closed; wrist -45 deg
  "Y": [1.0, 0.0, 0.0, 0.0, 1.0]       # thumb + pinky

wrist:
  # The thesis turns the wrist only for C (+45 deg), X (-45 deg) and the digit 0. Its digit 0
  # has the palm 45-90 deg from the camera (4.1); the wrist stops at +45 deg, so 0 goes to that
  # limit, on the same side as C (the "O" and "C" shapes face the same way in ASL).
  "0": 1.0
  "1": 0.5
  "2": 0.5
  "3": 0.5
  "4": 0.5
  "5": 0.5
  "6": 0.5
  "7": 0.5
  "8": 0.5
  "9": 0.5
  "A": 0.5
  "B": 0.5
  "C": 1.0
  "F": 0.5
  "I": 0.5
  "L": 0.5
  "U": 0.5
  "X": 0.0
  "Y": 0.5
