#!/usr/bin/env bash
# Checks cmake/FindLeapC.cmake on every SDK layout it claims to know, without touching the
# system: each layout is made in a temporary directory from the test double's LeapC.h and
# libLeapC.so.5 (build first: ./scripts/test.sh or catkin_make), and the system paths are
# re-rooted there with CMAKE_FIND_ROOT_PATH. Prints one line a layout; exits 1 on a mismatch.
#   test/leapc_double/check_find_leapc.sh [devel dir, default .ws/devel]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
devel="${1:-$root/.ws/devel}"
lib="$devel/lib/sign_hand_leapc_double/libLeapC.so.5"
header="$root/test/leapc_double/include/LeapC.h"
[ -e "$lib" ] || { echo "no $lib: build the workspace first" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

put() {  # put <dir of LeapC.h> <library path>
  mkdir -p "$1" "$(dirname "$2")"
  cp "$header" "$1/"
  cp -L "$lib" "$2"
}
config() {  # config <dir>: a LeapSDK 5.13 package config defining LeapSDK::LeapC
  mkdir -p "$1"
  echo 'add_library(LeapSDK::LeapC SHARED IMPORTED)' > "$1/LeapSDKConfig.cmake"
  printf 'set(PACKAGE_VERSION 5.13.2)\nif(PACKAGE_FIND_VERSION_MAJOR EQUAL 5)\n  set(PACKAGE_VERSION_COMPATIBLE TRUE)\nendif()\n' \
    > "$1/LeapSDKConfigVersion.cmake"
}
put "$tmp/service/usr/include" "$tmp/service/usr/lib/ultraleap-hand-tracking-service/libLeapC.so"
config "$tmp/service_config/usr/share/doc/ultraleap-hand-tracking-service/lib/cmake/LeapSDK"
put "$tmp/arm/opt/ultraleap/LeapSDK/include" "$tmp/arm/opt/ultraleap/LeapSDK/lib/libLeapC.so.5"
put "$tmp/lone/usr/include" "$tmp/lone/usr/lib/ultraleap-hand-tracking-service/libLeapC.so.5"
put "$tmp/tarball/LeapSDK/include" "$tmp/tarball/LeapSDK/lib/libLeapC.so"
put "$tmp/windows/LeapSDK/include" "$tmp/windows/LeapSDK/lib/x64/libLeapC.so"
mkdir -p "$tmp/none" "$tmp/proj"
cat > "$tmp/proj/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.16)
project(check NONE)
list(APPEND CMAKE_MODULE_PATH "$root/cmake")
if(REQUIRE)
  find_package(LeapC REQUIRED)
else()
  find_package(LeapC QUIET)
endif()
message(STATUS "LEAPC \${LeapC_FOUND} \${LEAPC_LIBRARY}")
CMAKE

failed=0
check() {  # check <name> <expect TRUE|FALSE|ERROR> <cmake args...>
  local name=$1 expect=$2 out got
  shift 2
  rm -rf "$tmp/build"
  if out=$(cmake -S "$tmp/proj" -B "$tmp/build" "$@" 2>&1); then
    got=$(echo "$out" | sed -n 's/^-- LEAPC \([A-Z]*\) \(.*\)/\1 \2/p')
  else
    got="ERROR $(echo "$out" | grep -m1 'Could NOT find' | sed 's/^ *//')"
  fi
  local verdict=ok
  [ "${got%% *}" = "$expect" ] || { verdict=MISMATCH; failed=1; }
  printf '%-8s %-15s expected %-5s got %s\n' "$verdict" "$name" "$expect" "${got//$tmp/}"
}
rooted() { echo -DCMAKE_FIND_ROOT_PATH="$tmp/$1" -DCMAKE_FIND_ROOT_PATH_MODE_INCLUDE=ONLY \
  -DCMAKE_FIND_ROOT_PATH_MODE_LIBRARY=ONLY -DCMAKE_FIND_ROOT_PATH_MODE_PACKAGE=ONLY; }
# shellcheck disable=SC2046
{
  check service TRUE $(rooted service)
  check service_config TRUE $(rooted service_config)
  check linux_arm TRUE $(rooted arm)
  check lone_so5 TRUE $(rooted lone)
  check tarball TRUE -DLEAPC_ROOT="$tmp/tarball"  # LEAPC_ROOT is searched first, before the system
  check windows_x64 FALSE -DLEAPC_ROOT="$tmp/windows"  # lib/x64 only on Windows (assumes no SDK installed here)
  check required ERROR -DREQUIRE=ON $(rooted none)
}
exit $failed
