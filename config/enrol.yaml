# enrol parameters (private namespace ~), loaded by launch/enrol.launch; its arguments set
# name, model, file, seconds_per_posture, labels, positions and operator_start. enrol
# (issue 10 item 7) prompts every posture of the base model at each position, records
# seconds_per_posture of it from hand_data_static as the recorder does (refused blocks asked
# again, accepted ones appended to ~file at once; the same command resumes), then adapts the
# base model to the signer and writes it beside the base: <model>.<name>.model (the base is
# never overwritten). Offline, from a recording: rosrun sign_hand enrol --recording FILE
# --model BASE --name NAME. The adaptation: eval/include/sign_hand/eval/enrolment.h.
# Operator topics: ~start and ~stop (std_msgs/Empty); ~status (std_msgs/String) and ~done
# (std_msgs/Bool, latched, true once the model is written).

name: ""               # the signer (required): letters, digits, _ and -; names the adapted model
model: ""              # the base model file (required), e.g. config/models/hri_letters.model
file: ""               # the recording (required; absolute path, created with its directory)
out: ""                # the adapted model; empty: <model without .model>.<name>.model beside it
base_train: ""         # SVM models only: their training frame files, space separated; empty: the
                       # files the model's [provenance] names (datasets/generated/..., made by
                       # scripts/generate_datasets.sh), looked up as given and under the package
seconds_per_posture: 5.0   # s of each posture, spread over the positions (bench_enrol: 2 s already
                           # gives most of the gain)
frame_rate: 120.0      # Hz, the Leap's rate: turns seconds into frames per position
labels: ""             # postures to prompt, space separated; empty: every class of the base model
positions: "centre up down left right"  # the thesis' five recording positions, each prompted in turn
operator_start: false  # true: each block starts on ~start; false: prepare_time after its prompt
prepare_time: 3.0      # s between a prompt and the automatic start (at the first usable frame)
max_unusable_fraction: 0.3  # refuse (and ask again) a block with more unusable frames than this
static_max_speed: 0.010     # m/s, the static gate (thesis 4.2: 10 mm/s); as the training's
progress_every: 60     # frames between progress lines
queue_size: 1000       # frames buffered on the subscription
reject_multiple_hands: false  # count frames with two hands in view as unusable
signer_share: 0.2      # the signer's copies / the base rows: their weight in the retraining
                       # (libsvm has no per-sample weights: rows are replicated; enrolment.h)
target_frr: -1.0       # false-reject rate the threshold aims at on the signer; < 0: the base's
exit_when_done: true   # end the node (and enrol.launch) once the model is written
