#!/usr/bin/env bash
# The main job: replay the bundled recording through the whole graph
# (leap_motion_node -> classifier_node -> hand/wrist_motor_node -> emulated servo board),
# print every recognised posture, then the summary against the recording's ground truth.
# Extra arguments go to roslaunch (e.g. bag:=/path/to/other.bag rate:=0).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sign_hand_setup
sign_hand_log "running the demo (roslaunch sign_hand replay.launch $*)"
exec roslaunch --screen sign_hand replay.launch "$@"
