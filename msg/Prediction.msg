# A recognised posture or gesture, as published by classifier_node on position_hand and
# position_wrist (relative to its namespace), and consumed by hand_motor_node and wrist_motor_node.
Header header             # stamp: the stamp of the HandFrame that completed the recognition
int64 source_frame_id     # leap_frame_id of that frame (-1 for manual commands)
# Dynamic gestures: the frames the gesture was matched over (as trimmed), first to last;
# a gesture is reported after its last frame (0 for postures and manual commands).
int64 first_frame_id
int64 last_frame_id

string label              # class name, e.g. "1", "A", "grab"; looked up in config/poses.yaml
float32 confidence        # classifier probability (SVM) or similarity (DTW), 0..1

uint8 KIND_STATIC=0       # static posture (SVM)
uint8 KIND_DYNAMIC=1      # dynamic gesture (ND-DTW)
uint8 KIND_MANUAL=2       # explicit targets from an operator or script
uint8 kind

bool rejected             # true: below the rejection threshold; motor nodes ignore it

# Manual control: when non-empty these targets are used instead of the label's pose.
# /position_hand: 5 values (thumb..pinky), /position_wrist: 1 value; each in [0,1]
# (fingers: 0 closed, 1 open; wrist: 0 = -45 deg, 0.5 = 0 deg, 1 = +45 deg). Clamped on use.
float32[] targets
