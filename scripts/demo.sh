#!/usr/bin/env bash
# The main job: the bundled recordings through the whole ROS graph
# (leap_motion_node -> classifier_node -> hand/wrist_motor_node -> emulated servo boards).
# For each recording: one line per recognised posture (time, label, confidence, the finger and
# wrist commands written to the serial port, latency) and per spotted gesture (its frames and
# the trajectory the motors played), then a summary against the recording's ground truth; at the
# end a table over all of them.
#
#   ./scripts/demo.sh                     all five bundled recordings (HRI/RRI x digits/letters,
#                                         and HRI digits mixed with the ten dynamic gestures)
#   ./scripts/demo.sh mode:=rri set:=letters [rate:=2] [bag:=...]   one run, roslaunch arguments
user_master_uri="${ROS_MASTER_URI:-}"  # before setup.bash sets its default
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sign_hand_setup

out_dir="$SIGN_HAND_WS/demo"
mkdir -p "$out_dir"

# Its own ROS master: 11311 unless something already listens there (a roscore, another demo,
# CI), then a free port of its own, so two runs on one machine never share a graph. A master
# the user chose (ROS_MASTER_URI set) is used as it is.
port_in_use() { (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
master_args=()
if [ -z "$user_master_uri" ]; then
  master_port=11311
  while port_in_use "$master_port"; do master_port=$((20000 + RANDOM % 20000)); done
  export ROS_MASTER_URI="http://localhost:$master_port"
  master_args=(-p "$master_port")
  [ "$master_port" = 11311 ] || sign_hand_log "port 11311 is taken: this demo's master is $ROS_MASTER_URI"
fi

run_one() {  # run_one NAME roslaunch-args...
  local name="$1"
  shift
  local log="$out_dir/$name.log" summary="$out_dir/$name.summary"
  rm -f "$summary"
  sign_hand_log "replay: $name ($*)"
  # roslaunch's own chatter goes to the log; the demo's lines and any warning or error show,
  # up to the end of the summary (after it, the graph shuts down and the motor nodes report
  # their boards' ptys vanishing, which is expected then and only noise here).
  # The emulated boards' ptys live in this run's directory: two demos (or a demo and CI) on one
  # machine never take each other's ports.
  roslaunch "${master_args[@]}" sign_hand replay.launch summary_file:="$summary" hand_link:="$out_dir/$name.hand.pty" \
    wrist_link:="$out_dir/$name.wrist.pty" "$@" 2>&1 | tee "$log" |
    awk '!done && /^\[demo\]|\[ WARN\]|\[ERROR\]|\[FATAL\]|ERROR:|RLException/ { print; fflush() }
         /^\[demo\] =+$/ { done = 1 }' || true
  if [ ! -s "$summary" ]; then
    sign_hand_log "replay $name did not finish (log: $log)"
    return 1
  fi
}

field() { sed -n "s/^$2: //p" "$1"; }

if [ $# -gt 0 ]; then
  run_one custom "$@"
  exit 0
fi

status=0
runs=("hri digits" "hri letters" "rri digits" "rri letters" "hri mixed")
for r in "${runs[@]}"; do
  set -- $r
  if [ "$2" = mixed ]; then
    run_one "$1_$2" mode:="$1" set:=digits gestures:=true || status=1
  else
    run_one "$1_$2" mode:="$1" set:="$2" || status=1
  fi
done

echo
printf '%-6s %-8s %9s %8s %9s %9s %10s %12s %10s %11s %10s %9s %10s %8s %11s\n' mode set postures correct rejected spurious \
  accuracy "latency p50" "p99" "hold p50" "hold p99" gestures precision recall "gest. p99"
for r in "${runs[@]}"; do
  set -- $r
  s="$out_dir/$1_$2.summary"
  [ -s "$s" ] || { printf '%-6s %-8s  (did not finish)\n' "$1" "$2"; continue; }
  g="-" p="-" rc="-" gl="-"
  if [ -n "$(field "$s" gestures)" ]; then
    g="$(field "$s" gestures_correct)/$(field "$s" gestures)"
    p="$(field "$s" spotting_precision_percent)%"
    rc="$(field "$s" spotting_recall_percent)%"
    gl="$(field "$s" gesture_latency_p99_ms) ms"
  fi
  printf '%-6s %-8s %9s %8s %9s %9s %9s%% %9s ms %7s ms %8s ms %7s ms %9s %10s %8s %11s\n' "$1" "$2" "$(field "$s" postures)" \
    "$(field "$s" correct)" "$(field "$s" rejected)" "$(field "$s" spurious)" "$(field "$s" accuracy_percent)" \
    "$(field "$s" latency_median_ms)" "$(field "$s" latency_p99_ms)" "$(field "$s" hold_latency_median_ms)" \
    "$(field "$s" hold_latency_p99_ms)" "$g" "$p" "$rc" "$gl"
done
echo "(latency: the frame that completed the recognition (mixed: the frame the hold completed) -> serial port;"
echo " hold p50/p99: the first frame of the signed hold (ground truth) -> serial port; spurious: postures"
echo " signed where none was held (transitions, gestures); gest. p99: a gesture's last frame -> its first"
echo " trajectory command."
echo " Mixed: a posture counts after config/classifier.yaml's posture_hold of stillness unless the motion"
echo " before it was a gesture's. Full logs and summaries: $out_dir)"
exit $status
