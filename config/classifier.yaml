# classifier_node parameters (private namespace ~). Loaded by the launch files. The node's table
# is ros/src/classifier_params.cpp (the defaults there must equal these: test/ros gtest); an
# unknown key is warned about, and a bad value stops the node at start, naming the parameter.

# The model: a file written by `rosrun sign_hand train` (config/models/*.model). The node checks
# that its feature is one it can compute; a missing or corrupt file is reported and retried.
model_path: ""               # set by the launch files from the mode (hri / rri)
model_retry_period: 5.0      # s between attempts to load a model that failed to load
rejection_threshold: -1.0    # < 0: the model's own (calibrated at training; thesis 4.4.3: 0.8); else 0..1

# Pre-processing (thesis 4.2 / 4.5)
static_max_speed: 0.010      # m/s: palm and every fingertip below this count as a held posture
average_window: 0.05         # s of still frames averaged before classifying (jitter of the distal phalanges;
                             #   6 frames at 120 frames/s, 3 at 60: the same smoothing at any frame rate; 0: none)
average_drift_ride_out: 0.1  # s of drift (over static_max_speed, every part under rearm_speed) inside a
                             #   still run that is skipped instead of restarting the averaging (0: none)
average_blip_ride_out: 0.4   # s of one fingertip's tracking blip (it jumps to rearm_speed within blip_rise
                             #   of being under static_max_speed, every other part under rearm_speed) inside
                             #   a still run skipped, not restarting the windows (a hold rides it out too)
blip_rise: 0.05              # s (simulated swaps and snaps ramp in 0.05 s; a finger starting to move takes 0.1 s+)
reject_multiple_hands: false # true: drop frames in which the device sees more than one hand
# Plausibility (issue 15): finite but impossible frames are invalid, counted per reason
# (out_of_range, implausible_hand, too_fast) and never classified. Generous defaults: the box is
# well beyond the Leap's interaction volume; the bundled people and robot A are far inside.
range_min_x: -1.0            # m, device frame (x right, y up, z toward the user): every position ...
range_min_y: -0.2            # ... (palm, fingertips, joints) must lie in this box
range_min_z: -1.0
range_max_x: 1.0
range_max_y: 1.2
range_max_z: 1.0
max_bone_length: 0.15        # m, any finger bone (human metacarpals ~0.07-0.1 m)
min_palm_width: 0.02         # m, index MCP to pinky MCP (adults ~0.05-0.08 m) ...
max_palm_width: 0.15         # ... within these bounds
max_frame_speed: 10.0        # m/s, palm and fingertips (fast signing ~2-3 m/s)
# Stream order (frame id and the source's stamp). When the two disagree by more than
# stream_max_jump (a clock step, a frame stamped in the future, restarted ids, a looping
# replay), the stream is discontinuous: filters, windows and the reference are reset, the
# frame is used, it is counted and warned about. Late frames are dropped (time_backwards),
# but never more than stream_max_dropped_run in a row.
stream_max_jump: 1.0         # s
stream_max_id_back: 1000     # frame ids this much lower than the last are a restart
stream_max_dropped_run: 30   # out-of-order frames dropped in a row at most (0.25 s at 120 frames/s)

# Post-processing: one event per held posture
debounce_window: 12          # classified frames considered (12 = 0.1 s at 120 frames/s)
debounce_min_fraction: 0.75  # share of the window one label must hold to be reported
rearm_after: 0.2             # s of transition-like motion after which the same posture counts again
rearm_after_absence: 0.5     # s without a usable hand that does the same (shorter: a dropout mid-hold)
rearm_speed: 0.05            # m/s: a part moving this fast is moving like a transition ...
rearm_moving_parts: 2        # ... when at least this many of palm + 5 fingertips do (one alone is a glitch)

queue_size: 500              # frames buffered on /hand_data_static
diagnostic_period: 1.0       # s between /diagnostics updates ("classifier: recognition": model, rates, rejections, drops)
status_period: 30.0          # s between status lines (counts of frames, drops, postures)
verbose: true                # log each recognised posture

# Dynamic gestures (thesis ch. 5; core/pipeline/gesture_spotter.h). Off unless a model is given:
# then /hand_data_dynamic is spotted continuously with the ND-DTW model and gestures are
# published with kind DYNAMIC on the same topics. The velocity routing uses static_max_speed:
# frames at or above it are moving (dynamic), below it still (static).
gesture_model_path: ""            # set by the launch files (arg gestures:=true): config/models/gestures.model
gesture_rejection_gamma: -1.0     # < 0: the model's own, per class (calibrated on spotted sessions, README)
gesture_sample_period: 0.2        # s between the frames a window is resampled to (thesis: 0.2 s, 30 frames)
gesture_min_duration: 3.4         # s, shortest window tried (gestures take 4-6 s, their moving part >= ~3.4 s;
                                  #   shorter windows fitted a gesture's tail, a transition and a held posture)
gesture_max_duration: 6.6         # s, longest window tried (30 x 0.2 s plus margin)
gesture_duration_step: 0.4        # s between the window lengths tried
gesture_evaluate_period: 0.05     # s between evaluations (every 6th frame at 120 frames/s)
gesture_min_moving_fraction: 0.5  # share of a window's frames that must move, else it is a static hold
# Streaming: a candidate is reported as soon as it can no longer improve (no fixed delay):
gesture_confirm_after: 0.2        # s the best candidate must stay unbeaten, and
gesture_end_settle: 0.2           # s its (trimmed) end must lie in the past, and then either
gesture_end_still: 0.5            # s the hand has been still (under static_max_speed), or
gesture_end_palm_travel: 0.015    # m the palm has travelled since its end (a transition), or every
                                  #   window starting with it has been tried (gesture_max_duration)
# ... unless the motion stopped where the match ends and a new movement began, which reports it
# at once (a match stops where the gesture stops; calibrated on simulated signers s20-s29):
gesture_end_stop_speed: 0.02      # m/s every part stays under ...
gesture_end_stop: 0.05            # ... for this long: a stop, beginning at most
gesture_end_stop_lead: 0.3        #   this long (s) before the candidate's (trimmed) end; then
gesture_end_onset_speed: 0.05     # m/s a part reaches ...
gesture_end_onset: 0.2            # ... within this long (s) after the stop: a brisk new movement
                                  #   (a gesture's own pauses and wrist reversals pick up slowly)
gesture_end_complete_ratio: 1.0   # and the candidate is a whole gesture: its cost against all of
                                  #   its class's templates over its best cost against a proper start
                                  #   of them (open-end DTW) is at least this; <= 0: no check
gesture_end_stop_confirm: 0.1     # s it must then stay unbeaten; windows ending more than
gesture_end_stop_reach: 0.1       #   this long (s) past the stop (into the next movement) no longer compete
gesture_end_travel_return_ratio: 0.7  # a partial candidate (the complete-ratio check fails) whose
                                  #   last frame lies farther from its first than this share of the
                                  #   farthest any of its frames gets (the turn of a wrist roll) is
                                  #   ended by palm travel only at gesture_end_palm_travel_away; <= 0: off
gesture_end_quiet_return_ratio: 0.2  # a whole candidate whose last frame lies within this share of
gesture_end_quiet_stop: 0.15      #   its farthest from its first (it came back), then a stop this long (s)
                                  #   beginning after it (gesture_end_stop_lead): over, however slowly the
                                  #   hand moves on (a short transition picks up slowly); <= 0: off
gesture_end_palm_travel_away: 0.03  # m (the palm moves 15-30 mm as the wrist rolls; a transition farther)
gesture_refractory_overlap: 0.4   # s a later gesture may overlap a reported one
gesture_repeat_gap: 0.6           # s: a window of the label just reported, starting before this long after its
                                  #   end, must score better than that report (else it is its tail matched
                                  #   again, with a held posture of its own handshape); < 0: off

# Arbitration by motion (gestures on; core/postprocess/recognition_arbiter.h). A gesture such as
# "one" (5 -> 1 -> 5) holds a handshape for most of a second, which the static path would report
# as a posture; the arbiter tells it from a posture by the motion, never by waiting.
# Calibrated on simulated validation signers s20-s29 (tools/score_sessions; docs/results.md).
posture_hold: 0.25                # s the hand must be still (static_max_speed) before a posture counts
hold_wobble_max: 0.1              # s of drift (over static_max_speed, under rearm_speed) a hold rides out
hold_rigid_drift_max: 0.4         # s of the whole hand drifting (fingertips still relative to the palm) a hold rides out
hold_dropout_max: 0.15            # s without a usable hand a hold rides out (it completes on the next usable frame)
hold_drift_break_max: 0.5         # s a hold broken by drift only may restart (else: transitional)
onset_frames: 12                  # frames (0.1 s) over which a part's rising speed ...
onset_monotony: 0.6               # ... rises in this share of the steps (tracking noise breaks a few) ...
onset_rise: 0.002                 # ... by this much in all (m/s) ...
onset_speed: 0.006                # ... to at least this (m/s): a movement is starting, the hold is not complete
onset_trend_rise: 0.003           # m/s: a fingertip's speed (relative to the palm) risen this much from its
                                  #   lowest in the hold may be a slow start ("click" leaving the open hand) ...
onset_trend_wait: 0.05            # ... so the hold waits up to this (s) past posture_hold for the onset to show;
onset_trend_fall_max: 0.002       # m/s: then a rise to onset_speed that never fell back more than this, and
                                  #   lies on a line (rise_fit_frames, rise_fit_r2), is a movement starting
                                  #   (dropped); a jitter burst swings or jumps (completes)
gesture_motion: 1.0               # s of movement before a hold ...
gesture_palm_travel: 0.02         # ... with the palm within this (m): a gesture reshaping the hand in place
transition_shape_lead: 0.1        # s: ... unless the shape change into the hold began with the palm moving
                                  #   (within this) and lasted under gesture_motion: a transition run on
                                  #   from a gesture's end (its palm may travel only 12 mm)
gesture_shape_lead: 0.3           # s: a handshape that changed for gesture_motion without a break (no
                                  #   gesture_shape_dip), the palm starting to move only this long after the
                                  #   shape did, is a gesture re-placed mid-way (the signer shifting the hand
                                  #   while the fingers close): its hold is no posture; 0: off
gesture_shape_dip: 0.025          # s with every fingertip under static_max_speed relative to the palm that ends
                                  #   a shape change (a transition starts from rest, a gesture ends at rest)
gesture_replace_travel: 0.04      # m: ... and the palm moved less than this (a re-placement, not a transition)
posture_cautious_labels: "5"      # comma-separated postures that begin gestures (the open hand starts grab,
                                  #   click, one, four, no): they wait posture_cautious_wait past posture_hold
                                  #   (within the 0.3 s budget), then are dropped if a fingertip's speed
                                  #   relative to the palm rises on a line (the slow start of "click"); "": none
posture_cautious_wait: 0.05       # s past posture_hold such a posture waits, then is decided
rise_fit_frames: 18               # frames (0.15 s) of each fingertip's speed fitted with a line ...
rise_fit_slope: 0.015             # ... rising at least this (m/s per s) ...
rise_fit_max_slope: 0.2           # ... and at most this (steeper: a jitter burst or a tracking blip) ...
rise_fit_r2: 0.75                 # ... explaining this share of the speed's variance (a smooth rise) ...
rise_fit_speed: 0.004             # ... to this (m/s, its newest 6 frames): a movement starting
steady_frames: 18                 # frames (0.15 s) over which each fingertip's velocity against the
                                  #   palm (a vector) is averaged at a posture_cautious_labels decision ...
steady_speed: 0.007               # ... m/s that mean reaches when the fingertip moves one way (the index
                                  #   of "click" 8-17 mm/s, often through a jitter burst the line fit
                                  #   misses; a held hand's fingertips wander under ~6 mm/s and jitter
                                  #   cancels over its 7 Hz period); 0: off ...
steady_wait: 0.1                  # ... then the posture waits up to this (s) more: still moving one way,
                                  #   a movement starting (dropped); else it goes out (a burst turned)
motion_break: 0.3                 # s still that ends a movement (shorter: a pause within it)
hold_reshape_speed: 0.02          # m/s: a movement in which fewer than rearm_moving_parts fingertips
                                  #   reach this against the palm kept the handshape (the whole hand
                                  #   re-placed; a transition turns the hand, 25-200 mm/s): the same
                                  #   label answered after a gesture's held handshape stays the gesture's
signing_space_max_distance: 0.42  # m: holds with the palm further from the device are no postures (resting)
signing_space_max_angle: 0.61     # rad (35 deg) off the device's axis: likewise
gesture_cover_slack: 0.3          # s around a reported gesture within which postures are superseded
# (rearm_after and rearm_after_absence above also end a hold waiting to complete, as they re-arm;
#  a hold must be entered by a movement of rearm_moving_parts parts at rearm_speed, or the hand
#  arriving: after one part alone, a tracking glitch, it is dropped.)
# Topic names are relative (resolved in the node's namespace: ROS_NAMESPACE, <group ns>) and
# remappable; the subscriptions are hand_data_static and hand_data_dynamic, the publications
# position_hand and position_wrist.
source_done_topic: leap_motion/replay_done  # latched true at the end of a recording: flush what waits
silence_timeout: 0.5              # s (wall clock) without a frame: the stream stopped, flush what waits
                                  #   (a held posture, a pending gesture) as at the end of a recording; <= 0: off
