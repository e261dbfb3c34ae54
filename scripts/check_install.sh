#!/usr/bin/env bash
# Checks the install space: `catkin_make install`, then, with only install/setup.bash sourced (no
# devel space, no source tree on the package path), the demo `roslaunch sign_hand replay.launch`
# must run to its summary. It also checks what the install space must hold and must not: every
# public header, the libraries, every node and tool, and no datasets/generated.
#
#   ./scripts/check_install.sh          # a fresh workspace, .ws_install (git-ignored), made anew
#   ./scripts/check_install.sh --reuse  # the install step of scripts/test.sh's built workspace
#                                       # (what CI runs: on a fresh clone that one is fresh too)
#
# .ws_install sits beside .ws at the same depth, so ccache's relative paths match and a tree
# that .ws has built already is mostly cache hits.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sign_hand_install_deps

start=$(date +%s)
if [ "${1:-}" = "--reuse" ]; then
  ws="$SIGN_HAND_WS"
  cmake_args=()
else
  ws="$SIGN_HAND_ROOT/.ws_install"
  rm -rf "$ws"
  mkdir -p "$ws/src"
  SIGN_HAND_WS="$ws" sign_hand_link_sources
  cmake_args=(-DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=OFF)
fi
rm -rf "$ws/install"
sign_hand_log "catkin_make install in $ws"
# An install space of earlier builds held these folders as links into the checkout; installing
# through such a link would write into the sources.
for dir in launch config urdf datasets; do
  [ -L "$ws/install/share/sign_hand/$dir" ] && rm -f "$ws/install/share/sign_hand/$dir"
done
(cd "$ws" && catkin_make install "${cmake_args[@]}" -j"$(nproc)" > "$ws/install.log" 2>&1) || {
  tail -n 60 "$ws/install.log"
  sign_hand_log "install build failed; full log: $ws/install.log"
  exit 1
}
sign_hand_log "built and installed in $(( $(date +%s) - start )) s"

fail=0
check() {  # check DESCRIPTION COMMAND...
  if "${@:2}"; then echo "  ok: $1"; else echo "  MISSING: $1"; fail=1; fi
}
inst="$ws/install"
headers=0
while IFS= read -r h; do
  headers=$((headers + 1))
  [ -f "$inst/include/${h#*/include/}" ] || { echo "  MISSING: header ${h#*/include/}"; fail=1; }
done < <(cd "$SIGN_HAND_ROOT" && git ls-files '*/include/sign_hand/*.h')  # not the LeapC double's test/leapc_double/include/
check "the $headers public headers" test "$headers" -gt 0
check "generated message headers" test -f "$inst/include/sign_hand/HandFrame.h"
have_libraries() { compgen -G "$inst/lib/libsign_hand_*.so" > /dev/null; }
check "libraries ($(cd "$inst/lib" 2>/dev/null && echo libsign_hand_*.so))" have_libraries
for src in "$SIGN_HAND_ROOT"/*_node "$SIGN_HAND_ROOT"/tools/*.cpp; do
  name=$(basename "$src" .cpp)
  check "executable $name" test -x "$inst/lib/sign_hand/$name"
done
for dir in launch config urdf datasets; do
  # A folder of its own, not a link back into the checkout.
  check "share/sign_hand/$dir" test -d "$inst/share/sign_hand/$dir" -a ! -L "$inst/share/sign_hand/$dir"
done
check "no datasets/generated" test ! -e "$inst/share/sign_hand/datasets/generated"

# A shell that knows only the install space: a fresh environment, then install/setup.bash.
port=$((20000 + RANDOM % 20000))
summary="$ws/install_replay.summary"
sign_hand_log "roslaunch sign_hand replay.launch from the install space (master port $port)"
env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 ROS_HOME="$ws/ros_home" \
    ROS_MASTER_URI="http://localhost:$port" bash -c '
  set -e
  source "$1/setup.bash"
  pkg=$(rospack find sign_hand)
  case "$pkg" in "$1"/*) ;; *) echo "rospack finds sign_hand at $pkg, not in $1"; exit 1;; esac
  echo "  ok: rospack find sign_hand = $pkg"
  timeout 300 roslaunch -p "$2" sign_hand replay.launch summary_file:="$3" > "$4" 2>&1
' _ "$inst" "$port" "$summary" "$ws/install_replay.log" || { tail -n 30 "$ws/install_replay.log"; fail=1; }
if [ -s "$summary" ]; then
  echo "  ok: the demo ran; its summary:"
  sed 's/^/    /' "$summary"
else
  echo "  MISSING: the demo's summary ($summary); log: $ws/install_replay.log"
  fail=1
fi
if [ "$fail" -ne 0 ]; then
  sign_hand_log "install space check FAILED"
  exit 1
fi
sign_hand_log "install space check passed in $(( $(date +%s) - start )) s"
