# Gesture trajectories: how the robot hand repeats each of the ten dynamic gestures of thesis 5.1
# (Fig. 5.1 and 5.2), as timed keyframes for the hand and for the wrist.
#
# Read with yaml-cpp (actuate/trajectory_file.h) by the motor nodes (~trajectories_file, passed
# by launch/motors.launch); hand_motor_node uses `hand`, wrist_motor_node `wrist`. A KIND_DYNAMIC Prediction whose label is a gesture here plays
# its trajectory; a KIND_STATIC one with the same name (the posture "L") still shows the pose
# from config/poses.yaml. Playback, interpolation and interruption: docs/motor_trajectories.md.
#
# Each keyframe is {time: s after the gesture starts, pose: "<label of config/poses.yaml>"} or
# {time: s, targets: [...]} (hand: thumb, index, middle, ring, pinky, 0 closed .. 1 open;
# wrist: one value, 0 = -45 deg, 0.5 = 0 deg, 1 = +45 deg; a bare number is fine for the wrist).
# Times start at 0 and strictly increase; between keyframes every joint moves along a
# minimum-jerk curve, so a pose repeated at two times is a hold. A keyframe with an unknown
# pose, a wrong number of targets or a time out of order drops that gesture's trajectory (with
# an error naming file:line, gesture and keyframe); a time or target that is not a finite
# number (targets: in [0,1]), or any other shape, stops the reader with file:line:column.
#
# Gesture names are read as text (a bare `no` is the name "no"); they are quoted all the same,
# since other YAML readers take YAML 1.1's `no` for the boolean false.
#
# Durations are 2.4-2.8 s; a human takes 4-6 s per gesture in the thesis' recordings, but the
# robot has no reason to sign slowly. The wrist swings of the rotation gestures take 0.7 s per
# 45 deg, within what the thesis' wrist servo does; tune on the real hand.

# --- Non-rotation gestures: the wrist stays at 0 deg -------------------------------------------

"grab":  # 5 -> A -> 5: the whole hand closes to a fist and opens again
  hand:
    - {time: 0.0, pose: "5"}
    - {time: 0.9, pose: "A"}
    - {time: 1.3, pose: "A"}
    - {time: 2.4, pose: "5"}
  wrist:
    - {time: 0.0, pose: "5"}
    - {time: 2.4, pose: "5"}

"click":  # 5, the index bends about halfway (one click), 5
  hand:
    - {time: 0.0, pose: "5"}
    - {time: 0.8, targets: [1.0, 0.5, 1.0, 1.0, 1.0]}
    - {time: 1.2, targets: [1.0, 0.5, 1.0, 1.0, 1.0]}
    - {time: 2.0, pose: "5"}
  wrist:
    - {time: 0.0, pose: "5"}
    - {time: 2.0, pose: "5"}

"one":  # 5 -> 1 -> 5: everything but the index closes and opens (the reverse of click)
  hand:
    - {time: 0.0, pose: "5"}
    - {time: 0.9, pose: "1"}
    - {time: 1.3, pose: "1"}
    - {time: 2.4, pose: "5"}
  wrist:
    - {time: 0.0, pose: "5"}
    - {time: 2.4, pose: "5"}

"four":  # 5 -> 4 -> 5: only the thumb folds and extends again
  hand:
    - {time: 0.0, pose: "5"}
    - {time: 0.8, pose: "4"}
    - {time: 1.2, pose: "4"}
    - {time: 2.0, pose: "5"}
  wrist:
    - {time: 0.0, pose: "5"}
    - {time: 2.0, pose: "5"}

"come":  # the four fingers close from 5 while the thumb holds (the reverse of four), and open
  hand:
    - {time: 0.0, pose: "5"}
    - {time: 0.9, targets: [1.0, 0.0, 0.0, 0.0, 0.0]}
    - {time: 1.3, targets: [1.0, 0.0, 0.0, 0.0, 0.0]}
    - {time: 2.4, pose: "5"}
  wrist:
    - {time: 0.0, pose: "5"}
    - {time: 2.4, pose: "5"}

# --- Rotation gestures: a handshape held while the wrist turns 0 -> -45 -> +45 -> 0 deg -------
# The hand's list holds the shape from the start; the wrist's is the same path for all five.

"no":  # handshape 5
  hand:
    - {time: 0.0, pose: "5"}
    - {time: 2.8, pose: "5"}
  wrist:
    - {time: 0.0, targets: 0.5}
    - {time: 0.7, targets: 0.0}
    - {time: 2.1, targets: 1.0}
    - {time: 2.8, targets: 0.5}

"good":  # handshape Y (thumb + pinky)
  hand:
    - {time: 0.0, pose: "Y"}
    - {time: 2.8, pose: "Y"}
  wrist:
    - {time: 0.0, targets: 0.5}
    - {time: 0.7, targets: 0.0}
    - {time: 2.1, targets: 1.0}
    - {time: 2.8, targets: 0.5}

"ok":  # handshape 9 (thumb meets index)
  hand:
    - {time: 0.0, pose: "9"}
    - {time: 2.8, pose: "9"}
  wrist:
    - {time: 0.0, targets: 0.5}
    - {time: 0.7, targets: 0.0}
    - {time: 2.1, targets: 1.0}
    - {time: 2.8, targets: 0.5}

"L":  # handshape L (thumb + index)
  hand:
    - {time: 0.0, pose: "L"}
    - {time: 2.8, pose: "L"}
  wrist:
    - {time: 0.0, targets: 0.5}
    - {time: 0.7, targets: 0.0}
    - {time: 2.1, targets: 1.0}
    - {time: 2.8, targets: 0.5}

"love":  # ILY: thumb, index and pinky open (not in the pose table: explicit targets)
  hand:
    - {time: 0.0, targets: [1.0, 1.0, 0.0, 0.0, 1.0]}
    - {time: 2.8, targets: [1.0, 1.0, 0.0, 0.0, 1.0]}
  wrist:
    - {time: 0.0, targets: 0.5}
    - {time: 0.7, targets: 0.0}
    - {time: 2.1, targets: 1.0}
    - {time: 2.8, targets: 0.5}
