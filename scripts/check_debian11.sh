#!/usr/bin/env bash
# Portability check: build the package and run its core gtests inside a Debian 11 (bullseye) root,
# which carries GCC 10.2, CMake 3.18, catkin 0.8.9 and roscpp 1.15.9 -- the toolchain generation of
# Ubuntu 20.04 + ROS Noetic. It catches what Debian 12's GCC 12 accepts and a lab PC does not
# (floating-point std::to_chars/from_chars, newer CMake, newer ROS headers).
#
#   ./scripts/check_debian11.sh          # makes the root once (~3 min), then builds the tree as it is
#   ./scripts/check_debian11.sh --root-only   # only makes (or checks) the cached root
#
# The root is cached outside the repository (SIGN_HAND_DEBIAN11_ROOT) so that fresh clones reuse it;
# delete it to start over. It needs root (or mmdebstrap's unshare mode) and the Debian registry.
set -euo pipefail

SIGN_HAND_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ROOTFS="${SIGN_HAND_DEBIAN11_ROOT:-/var/cache/sign_hand/debian11}"
JOBS="${SIGN_HAND_JOBS:-$(nproc)}"
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"

log() { printf '\033[1m[debian11]\033[0m %s\n' "$*"; }

# Bullseye's names for what scripts/common.sh installs on Debian 12 (the build and test part).
BULLSEYE_DEBS=(
  g++ cmake make catkin ros-core-dev ros-message-generation ros-message-runtime
  libroscpp-dev libroslib-dev librosbag-dev libstd-msgs-dev libsensor-msgs-dev libtf2-msgs-dev
  librostest-dev python3-rostest libsvm-dev liburdfdom-dev liburdfdom-headers-dev libeigen3-dev
  libgtest-dev googletest libyaml-cpp-dev zlib1g-dev ccache
  libdiagnostic-updater-dev libstd-srvs-dev libgeometry-msgs-dev libtf2-ros-dev
  libvisualization-msgs-dev libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  pkg-config libcairo2-dev fonts-dejavu-core
)
# Not here on purpose: libcli11-dev. Bullseye, like Ubuntu 20.04, has no CLI11 package, so this
# check builds the tools with the headers in third_party/CLI11, as a lab PC does.

if [ "$(id -u)" -ne 0 ]; then
  echo "check_debian11.sh: needs root (chroot into $ROOTFS)" >&2
  exit 2
fi
command -v mmdebstrap >/dev/null || { echo "check_debian11.sh: mmdebstrap is not installed" >&2; exit 2; }

start=$(date +%s)
stamp="$ROOTFS/.sign_hand_packages"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "${BULLSEYE_DEBS[*]}" ]; then
  log "making the bullseye root in $ROOTFS"
  rm -rf "$ROOTFS"
  mkdir -p "$(dirname "$ROOTFS")"
  # The archive this machine's apt already uses, bullseye's main suite only: mmdebstrap's default
  # adds the security suite, whose index can name files a mirror no longer has.
  mirror="${SIGN_HAND_DEBIAN_MIRROR:-$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null \
    | sed -n 's/^URIs: *\([^ ]*\).*/\1/p' | grep -v security | head -n1)}"
  [ -n "$mirror" ] || mirror=$(sed -n 's/^deb \(\[[^]]*\] \)\?\([^ ]*\) .*/\2/p' /etc/apt/sources.list 2>/dev/null \
    | grep -v security | head -n1)
  mmdebstrap --variant=apt --include="$(IFS=,; echo "${BULLSEYE_DEBS[*]}")" \
    bullseye "$ROOTFS" ${mirror:+"deb $mirror bullseye main"} > "$ROOTFS.log" 2>&1 \
    || { tail -n 40 "$ROOTFS.log"; exit 1; }
  printf '%s' "${BULLSEYE_DEBS[*]}" > "$stamp"
fi
made=$(date +%s)
[ "${1:-}" = "--root-only" ] && { log "root ready in $ROOTFS"; exit 0; }
log "root ready ($((made - start)) s): $(chroot "$ROOTFS" g++ --version | head -n1)," \
  "roscpp $(chroot "$ROOTFS" dpkg-query -W -f='${Version}' libroscpp-dev)"

# A fresh workspace inside the root with a copy of the tracked tree (what a clone would have).
ws="$ROOTFS/ws"
rm -rf "$ws"
mkdir -p "$ws/src/sign_hand"
git -C "$SIGN_HAND_ROOT" ls-files -z --cached --others --exclude-standard \
  | (cd "$SIGN_HAND_ROOT" && xargs -0 cp --parents -t "$ws/src/sign_hand" 2>/dev/null || true)
# Files deleted in the work tree but still in the index are skipped by cp; nothing else is.

# What runs inside the root: the package's build, its test binaries, then every catkin_add_gtest
# (the ROS-free unit tests; the rostests need a ROS graph and are left to scripts/test.sh).
cat > "$ws/run.sh" <<'INNER'
set -e
cd /ws
# One invocation for the package and its tests: a second catkin_make here (catkin 0.8.9,
# CMake 3.18) reconfigures and recompiles the whole library.
# ccache: its cache lives in the cached root, so a second check rebuilds only what changed.
export CCACHE_DIR=/var/cache/ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
catkin_make all tests -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$JOBS" \
  > build.log 2>&1 || { tail -n 60 build.log; echo "BUILD FAILED"; exit 1; }
echo "built: $(grep -c 'Built target' build.log) targets"
# Bullseye has no CLI11 package: the tools must have been built with the bundled headers.
grep -q 'using third_party/CLI11' build.log || { echo "CLI11 fallback not taken"; exit 1; }
echo "CLI11: third_party/CLI11 fallback used"
rm -rf build/test_results
make -C build run_tests_sign_hand_gtest -j1 > test.log 2>&1 || true
grep -E '^\[ *FAILED *\]' test.log || true
results=$(catkin_test_results build/test_results) && rc=0 || rc=$?
echo "$results" | tail -n 3
ran=$(echo "$results" | sed -n 's/^Summary: \([0-9]*\) tests.*/\1/p')
[ "${ran:-0}" -gt 0 ] || { echo "no gtest ran"; exit 1; }
exit "$rc"
INNER

log "building the package with catkin_make (-j$JOBS) and running the core gtests"
set +e
# A private mount namespace, so /proc and a private devpts (the pty tests of the serial port
# and motor link open ptys) are mounted for the build only and vanish with it.
unshare --mount --fork sh -c "mount -t proc proc '$ROOTFS/proc' && mkdir -p '$ROOTFS/dev/pts' \
  && mount -t devpts -o newinstance,ptmxmode=0666 devpts '$ROOTFS/dev/pts' \
  && mount --bind '$ROOTFS/dev/pts/ptmx' '$ROOTFS/dev/ptmx' && exec chroot '$ROOTFS' \
  /usr/bin/env -i PATH=/usr/bin:/bin HOME=/root LANG=C.UTF-8 JOBS=$JOBS bash /ws/run.sh"
rc=$?
set -e
log "done in $(( $(date +%s) - start )) s (root $((made - start)) s), exit $rc; logs: $ws/build.log, $ws/test.log"
exit $rc
