#!/usr/bin/env bash
# The core gtests under AddressSanitizer + UndefinedBehaviorSanitizer (issue 15): a separate,
# git-ignored catkin workspace (.ws_sanitize/) built with -fsanitize=address,undefined, then
# every gtest of the given libraries (default: core; any of core actuate sim eval ros) run from
# the repository root. Any sanitizer report stops that test (halt_on_error) and fails the run;
# LeakSanitizer is on. A pre-landing check, not part of ./scripts/test.sh (see README
# "Sanitizers" for its duration). Usage:
#   ./scripts/check_sanitizers.sh [library ...]      e.g.  ./scripts/check_sanitizers.sh core actuate
# SIGN_HAND_SANITIZE_WS chooses another workspace; SIGN_HAND_FUZZ_ITERATIONS etc. pass through.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
SIGN_HAND_WS="${SIGN_HAND_SANITIZE_WS:-$SIGN_HAND_ROOT/.ws_sanitize}"
libraries=("$@")
[ ${#libraries[@]} -eq 0 ] && libraries=(core)

sign_hand_install_deps
tests=()
for lib in "${libraries[@]}"; do
  [ -d "$SIGN_HAND_ROOT/test/$lib" ] || { sign_hand_log "no test/$lib"; exit 1; }
  for src in "$SIGN_HAND_ROOT/test/$lib"/test_*.cpp; do
    tests+=("$(basename "$src" .cpp)")
  done
done

mkdir -p "$SIGN_HAND_WS/src" "$ROS_HOME"
sign_hand_link_sources
# -O1 keeps the stack traces exact and the run fast; -fno-sanitize-recover makes UBSan's
# findings fatal (by default it prints and goes on, and the test would pass).
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
sign_hand_log "building ${#tests[@]} gtests with ASan + UBSan in $SIGN_HAND_WS"
start=$(date +%s)
(cd "$SIGN_HAND_WS" && catkin_make -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_CXX_FLAGS="$san" -DCMAKE_C_FLAGS="$san" \
    -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_SHARED_LINKER_FLAGS="$san" \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$(nproc)" "${tests[@]}" \
    > "$SIGN_HAND_WS/build.log" 2>&1) || {
  tail -n 40 "$SIGN_HAND_WS/build.log"
  sign_hand_log "sanitizer build failed; full log: $SIGN_HAND_WS/build.log"
  exit 1
}
built=$(date +%s)
sign_hand_log "built in $((built - start)) s; running"

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=()
passed=0
log_dir="$SIGN_HAND_WS/test_logs"
mkdir -p "$log_dir"
for t in "${tests[@]}"; do
  bin=$(find "$SIGN_HAND_WS/devel/lib/sign_hand" "$SIGN_HAND_WS/build" -type f -name "$t" \
        -perm -u+x 2>/dev/null | head -n 1)
  if [ -z "$bin" ]; then
    failed+=("$t (not built)")
    continue
  fi
  if (cd "$SIGN_HAND_ROOT" && "$bin" > "$log_dir/$t.log" 2>&1); then
    passed=$((passed + 1))
    printf '  ok    %-36s %s\n' "$t" "$(grep -E '^\[  PASSED  \]' "$log_dir/$t.log" | head -n 1)"
  else
    failed+=("$t")
    printf '  FAIL  %-36s (log: %s)\n' "$t" "$log_dir/$t.log"
    grep -E "ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY:|\[  FAILED  \]" \
      "$log_dir/$t.log" | head -n 8 | sed 's/^/        /'
  fi
done
sign_hand_log "ASan + UBSan: ${passed} of ${#tests[@]} gtests passed in $(($(date +%s) - built)) s" \
  "(build $((built - start)) s)"
if [ ${#failed[@]} -ne 0 ]; then
  sign_hand_log "FAILED: ${failed[*]}"
  exit 1
fi
