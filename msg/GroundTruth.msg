# What the simulated signer is doing over a span of frames; recorded into simulated bags on
# /ground_truth and republished by the replay source so a monitor can score the pipeline.
Header header             # stamp: stamp of first_frame_id's frame
int64 first_frame_id      # leap_frame_id of the first frame in the span
int64 last_frame_id       # leap_frame_id of the last frame in the span
string label              # posture / gesture name, "" for transitions and idle movement
uint8 KIND_STATIC=0
uint8 KIND_DYNAMIC=1
uint8 KIND_TRANSITION=2
uint8 kind
