#!/usr/bin/env bash
# Builds and runs every test (core gtests and rostests); fails if any test fails or none ran.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sign_hand_setup
cd "$SIGN_HAND_WS"
rm -rf build/test_results
sign_hand_log "running tests"
set +e
# The test executables build on every core; the tests themselves then run one at a time
# (-j1), because the rostests replay in real time and share the machine.
catkin_make tests -j"$(nproc)" -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$SIGN_HAND_WS/test.log" 2>&1
build_rc=$?
catkin_make run_tests -j1 -DPYTHON_EXECUTABLE=/usr/bin/python3 >> "$SIGN_HAND_WS/test.log" 2>&1
run_rc=$?
[ "$build_rc" -ne 0 ] && run_rc=$build_rc
set -e
grep -E "^\[ *(RUN|OK|FAILED|PASSED) *\]|^\[ROSTEST\]|FAILURE|ERROR" "$SIGN_HAND_WS/test.log" | grep -v "^\[ RUN" | tail -n 200 || true
results=$(catkin_test_results build/test_results 2>&1) && summary_rc=0 || summary_rc=$?
echo "$results" | tail -n 20
ran=$(echo "$results" | sed -n 's/^Summary: \([0-9]*\) tests.*/\1/p')
if [ "$run_rc" -ne 0 ] || [ "$summary_rc" -ne 0 ]; then
  sign_hand_log "tests FAILED (log: $SIGN_HAND_WS/test.log)"
  exit 1
fi
if [ -z "$ran" ] || [ "$ran" -eq 0 ]; then
  sign_hand_log "no tests ran: treating as failure"
  exit 1
fi
sign_hand_log "all $ran tests passed"
