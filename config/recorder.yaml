# recorder parameters (private namespace ~), loaded by launch/record.launch; the launch
# arguments override mode, subject, file, labels, positions, frames_per_position,
# operator_start and gestures. The recorder appends accepted samples to ~file (a frame file,
# datasets/README.md), each as one fsynced block: an interrupted session (Ctrl-C, kill, power
# loss) keeps every sample it accepted, and running it again resumes with what is missing.
# Operator topics: ~start and ~stop (std_msgs/Empty); it reports on ~status (std_msgs/String,
# "<kind>: <text>") and ~done (std_msgs/Bool, latched, true when everything is recorded).

mode: static           # static (postures, thesis 4.1; frames from /hand_data_static) or dynamic
                       # (gestures, thesis 5.1-5.2; frames from /hand_data_dynamic)
subject: ""            # who signs (the frame files' subject column): required, no commas or spaces
file: ""               # the frame file to append to (absolute path; created with its directory)
exit_when_done: true   # end the node (and so record.launch) once everything is recorded
queue_size: 1000       # frames buffered on the subscription (an fsync must not drop frames)
reject_multiple_hands: false  # count frames with two hands in view as unusable (as the classifier's option)

# --- static postures (thesis 4.1) ---
# Postures to record, in prompt order; a space-separated string (or a YAML list of strings).
# HRI: "0 1 2 3 4 5 6 7 8 9 A B C F I L U X Y"; RRI: "0 1 2 3 4 5 6 7 8 9 A C I L X Y".
labels: "0 1 2 3 4 5 6 7 8 9"
positions: "centre up down left right"  # the thesis' five recording positions (4.1.2), each prompted in turn;
                                        # the robot hand (RRI) was recorded at "centre" only
frames_per_position: 240     # raw frames kept per posture and position (2 s at 120 fps; the thesis took 2,000)
operator_start: false        # true: each block starts on ~start; false: prepare_time after its prompt
prepare_time: 3.0            # s between a prompt and the automatic start (at the first usable frame)
# A block is refused, and asked again, when more than this fraction of its frames would be
# dropped by the training pipeline (invalid, out of order, or over the static gate).
max_unusable_fraction: 0.3
static_max_speed: 0.010      # m/s, the static gate (thesis 4.2: 10 mm/s); keep equal to train's
progress_every: 60           # frames between progress lines

# --- dynamic gestures (thesis 5.1-5.2) ---
gestures: "grab click one four come no good ok L love"  # in prompt order
samples_per_gesture: 10      # thesis: ten samples per class
frames_per_sample: 30        # thesis: 30 frames ...
frame_interval: 0.2          # s, ... one every 0.2 s
max_invalid_fraction: 0.2    # refuse a sample with more invalid frames than this, before pre-processing
max_interior_invalid_run: 5  # thesis: a run of more than 5 invalid frames (1 s) drops the sample
max_trim_fraction: 0.3       # thesis: more than 30 % of the frames trimmed as motionless drops it
trim_motion_threshold: 0.1   # motion below this fraction of the sample's largest counts as still (GRT)
min_length: 10               # frames left after trimming
check_hand_up: true          # thesis 5.3: the hand must point up
gesture_progress_every: 5    # captured frames between progress lines
