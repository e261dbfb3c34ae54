# Shared set-up for the README's commands: Debian packages, the catkin workspace, the build.
# Sourced by scripts/demo.sh and scripts/test.sh; every step is skipped when already done.
set -euo pipefail

SIGN_HAND_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The workspace lives beside the sources but is git-ignored (.gitignore: /.ws/).
SIGN_HAND_WS="${SIGN_HAND_WS:-$SIGN_HAND_ROOT/.ws}"

# Debian 12's ROS 1 (Noetic-era) packages and the libraries the core uses.
SIGN_HAND_DEBS=(
  ros-core-dev catkin python3-rostest python3-rosbag librosbag-dev rosbash
  libstd-msgs-dev ros-message-generation ros-message-runtime python3-roslaunch
  libsvm-dev liburdfdom-dev libeigen3-dev libgtest-dev socat g++ cmake
  libsensor-msgs-dev ros-robot-state-publisher libtf2-msgs-dev
  pkg-config libcairo2-dev fonts-dejavu-core zlib1g-dev libyaml-cpp-dev libcli11-dev
)

# pyenv's python3 shadows the system one, which is the one with the ROS Python modules.
export PATH="/usr/bin:/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$SIGN_HAND_WS/ros_home}"

sign_hand_log() { printf '\033[1m[sign_hand]\033[0m %s\n' "$*"; }

sign_hand_install_debs() {
  local missing=()
  for p in "${SIGN_HAND_DEBS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  sign_hand_log "installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

# The workspace's src/sign_hand mirrors the repository entry by entry (symlinks), not as one
# link to the root: the root holds the workspace itself, and a package directory that contains
# its own workspace sends rosrun's and rospack's directory walks round in a loop.
sign_hand_link_sources() {
  local pkg="$SIGN_HAND_WS/src/sign_hand" entry name
  [ -L "$pkg" ] && rm -f "$pkg"  # the single-link layout of earlier checkouts
  mkdir -p "$pkg"
  for entry in "$SIGN_HAND_ROOT"/* "$SIGN_HAND_ROOT"/.ci; do
    name=$(basename "$entry")
    [ -e "$entry" ] || continue
    [ "$entry" = "$SIGN_HAND_WS" ] && continue
    ln -sfn "$entry" "$pkg/$name"
  done
  for link in "$pkg"/*; do  # entries removed from the repository
    [ -L "$link" ] && [ ! -e "$link" ] && rm -f "$link"
  done
  return 0
}

sign_hand_build() {
  mkdir -p "$SIGN_HAND_WS/src" "$ROS_HOME"
  sign_hand_link_sources
  sign_hand_log "building in $SIGN_HAND_WS"
  (cd "$SIGN_HAND_WS" && catkin_make -DCMAKE_BUILD_TYPE=Release \
      -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$(nproc)" "$@" > "$SIGN_HAND_WS/build.log" 2>&1) || {
    tail -n 60 "$SIGN_HAND_WS/build.log"
    sign_hand_log "build failed; full log: $SIGN_HAND_WS/build.log"
    return 1
  }
  # setup.bash reads unset variables; relax -u while sourcing it.
  set +u
  # shellcheck disable=SC1091
  source "$SIGN_HAND_WS/devel/setup.bash"
  set -u
}

sign_hand_setup() {
  sign_hand_install_debs
  sign_hand_build "$@"
}
