# classifier_node parameters (private namespace ~). Loaded by the launch files.

# The model: a file written by `rosrun sign_hand train` (config/models/*.model). The node checks
# that its feature is one it can compute; a missing or corrupt file is reported and retried.
model_path: ""               # set by the launch files from the mode (hri / rri)
model_retry_period: 5.0      # s between attempts to load a model that failed to load
rejection_threshold: -1.0    # < 0: the model's own (thesis 4.4.3: 0.8); else 0..1

# Pre-processing (thesis 4.2 / 4.5)
static_max_speed: 0.010      # m/s: palm and every fingertip below this count as a held posture
average_window: 6            # still frames averaged before classifying (jitter of the distal phalanges)
reject_multiple_hands: false # true: drop frames in which the device sees more than one hand

# Post-processing: one event per held posture
debounce_window: 12          # classified frames considered (12 = 0.1 s at 120 frames/s)
debounce_min_fraction: 0.75  # share of the window one label must hold to be reported
rearm_after: 0.2             # s of transition-like motion after which the same posture counts again
rearm_after_absence: 0.5     # s without a usable hand that does the same (shorter: a dropout mid-hold)
rearm_speed: 0.05            # m/s: a part moving this fast is moving like a transition ...
rearm_moving_parts: 2        # ... when at least this many of palm + 5 fingertips do (one alone is a glitch)

queue_size: 500              # frames buffered on /hand_data_static
status_period: 30.0          # s between status lines (counts of frames, drops, postures)
verbose: true                # log each recognised posture
