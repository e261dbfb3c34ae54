# leap_motion_node parameters (private namespace ~). Loaded by launch/replay.launch and
# launch/lab.launch; launch arguments override source, bag and rate.

# Where frames come from: "leapc" (the device through the Ultraleap SDK; needs a build that
# found LeapC), "replay" (a recording: ~bag or ~frame_file) or "simulator" (the hand simulator).
source: replay

# --- replay ---
bag: ""                       # rosbag with sign_hand/HandFrame messages (e.g. datasets/demo_hri_digits.bag)
frame_file: ""                # or a frame file (datasets/README.md); give exactly one of the two
bag_topic: /hand_data_static  # topic holding the frames inside the bag
truth_topic: /ground_truth    # topic holding sign_hand/GroundTruth spans inside the bag, if any
rate: 1.0                     # 1 = real time, 2 = twice as fast, 0 = as fast as possible
loop: false                   # start again at the end (ids keep increasing across loops)

# --- leapc ---  (the device through the Ultraleap SDK 5.4 or newer; README "Leap SDK on the lab PC")
preferred_hand: any           # any, left or right: which hand to carry when several are seen
tracking_mode: desktop        # desktop (device on the table, looking up), head_mounted or screentop
                              # (LeapSetTrackingMode); "" leaves the service's own setting
device_serial: ""             # serial of the device to use when several are plugged in (the node logs
                              # the serials it sees); "" = the service's default device
reconnect_backoff_min: 0.05   # s to wait after LeapPollConnection fails (no service); doubles each
reconnect_backoff_max: 2.0    # time up to this, so a missing service costs a few polls a second
lost_frame_period: 0.1        # s: while no device streams (~status not "tracking") an invalid frame
                              # (valid false, no hand) this often, so postures and gestures end
clock_resync: 1.0             # s between re-measurements of the LeapC clock -> ROS time offset
                              # (LeapGetNow); live frames are stamped with their tracking time
# Hand confidence: Gemini always reports 1.0 (the SDK documents LEAP_HAND::confidence as unused),
# so nothing should be tuned on it from live data; recordings and the simulator vary it.

# --- simulator ---
sim_mode: hri                 # hri (human subject, HRI posture set) or rri (robot hand, RRI set)
sim_seed: 1                   # the simulated signer and every random choice follow from it
sim_subject: 100              # subject index (training sets use 0-9, test sets 10-19)
sim_sequence: ""              # labels to sign in order, space separated; "" = random, forever
sim_urdf: ""                  # HRI: the human hand; "" = urdf/human_hand.urdf of the package
sim_robot_urdf: ""            # RRI: robot A's hand; "" = urdf/robot_hand.urdf of the package
sim_poses: ""                 # RRI: the pose table robot A performs; "" = config/poses.yaml

# --- all sources ---
frame_id: leap_hands          # header.frame_id: the Leap device frame (see msg/HandFrame.msg)
publish_dynamic: true         # also publish every frame on /hand_data_dynamic (the dynamic path, thesis Fig. 3.6)
queue_size: 200               # publisher queue (frames)
wait_for_subscribers: 0       # recordings: wait until this many nodes subscribe to /hand_data_static
wait_timeout: 10.0            # s, then start anyway (with a warning)
start_delay: 0.0              # s to wait after that, so every node has connected
# /diagnostics "leap_motion: frames": device attached (LeapC: ~status), frame rate and the share
# of invalid frames (no hand, tracking lost) over each period; ERROR without service or device,
# WARN when no frame came or more than max_invalid_fraction were invalid.
diagnostic_period: 1.0        # s between /diagnostics updates
max_invalid_fraction: 0.5     # share of a period's frames that may be invalid before WARN
