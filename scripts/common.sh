# Shared set-up for the README's commands: dependencies, the catkin workspace, the build.
# Sourced by scripts/demo.sh and scripts/test.sh; every step is skipped when already done.
# Two worlds: a ROS 1 distribution under /opt/ros (Noetic on Ubuntu 20.04, the lab PC) is sourced
# and rosdep installs package.xml's dependencies; without one, Debian's or Ubuntu's own ROS 1
# packages (SIGN_HAND_DEBS) are installed with apt. SIGN_HAND_ROS_DISTRO=none forces the latter.
set -euo pipefail

SIGN_HAND_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The workspace lives beside the sources but is git-ignored (.gitignore: /.ws/).
SIGN_HAND_WS="${SIGN_HAND_WS:-$SIGN_HAND_ROOT/.ws}"

# Debian 12's ROS 1 (Noetic-era) packages and the libraries the core uses (without /opt/ros);
# gcc-avr/avr-libc build the servo boards' firmware, simavr/libsimavr-dev run it in the
# firmware-in-the-loop tests.
SIGN_HAND_DEBS=(
  ros-core-dev catkin python3-rostest python3-rosbag librosbag-dev rosbash
  libstd-msgs-dev ros-message-generation ros-message-runtime python3-roslaunch
  libsvm-dev liburdfdom-dev libeigen3-dev libgtest-dev socat g++ cmake
  libsensor-msgs-dev ros-robot-state-publisher libtf2-msgs-dev
  pkg-config libcairo2-dev fonts-dejavu-core zlib1g-dev libyaml-cpp-dev libcli11-dev
  gcc-avr avr-libc make simavr libsimavr-dev clang-format
  libdiagnostic-updater-dev libstd-srvs-dev libgeometry-msgs-dev libtf2-ros-dev
  libvisualization-msgs-dev libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  python3-tf2-msgs python3-diagnostic-msgs
)

# pyenv's python3 shadows the system one, which is the one with the ROS Python modules.
export PATH="/usr/bin:/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$SIGN_HAND_WS/ros_home}"

sign_hand_log() { printf '\033[1m[sign_hand]\033[0m %s\n' "$*"; }

sign_hand_sudo() {
  if [ "$(id -u)" -ne 0 ]; then sudo "$@"; else "$@"; fi
}

# The ROS 1 distribution under /opt/ros to use, or nothing: $SIGN_HAND_ROS_DISTRO, else the
# sourced $ROS_DISTRO, else noetic, else the only other one with roscpp (ROS 2 has none).
sign_hand_opt_ros() {
  local want="${SIGN_HAND_ROS_DISTRO:-${ROS_DISTRO:-}}" d
  [ "$want" = none ] && return 0
  for d in ${want:+/opt/ros/$want} /opt/ros/noetic /opt/ros/*; do
    if [ -f "$d/setup.bash" ] && [ -d "$d/share/roscpp" ]; then
      echo "$d"
      return 0
    fi
  done
  return 0
}

# /opt/ros/<distro>: source it, then let rosdep install package.xml's keys (rosdep's own
# database needs `rosdep init` once per machine and `rosdep update` once per user).
sign_hand_install_rosdeps() {
  local ros="$1"
  set +u
  # shellcheck disable=SC1091
  source "$ros/setup.bash"
  set -u
  if ! command -v rosdep > /dev/null; then
    sign_hand_log "installing rosdep"
    sign_hand_sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive sign_hand_sudo apt-get install -y -qq python3-rosdep
  fi
  # rosdep keeps its cache in ~/.ros, not in the workspace's ROS_HOME.
  if [ ! -e /etc/ros/rosdep/sources.list.d/20-default.list ]; then
    sign_hand_log "rosdep init (once per machine)"
    sign_hand_sudo env -u ROS_HOME rosdep init
  fi
  if [ ! -d "$HOME/.ros/rosdep/sources.cache" ]; then
    sign_hand_log "rosdep update (once per user)"
    env -u ROS_HOME rosdep update
  fi
  if ! env -u ROS_HOME rosdep check --from-paths "$SIGN_HAND_ROOT" --ignore-src > /dev/null 2>&1; then
    sign_hand_log "installing package.xml's dependencies with rosdep ($ROS_DISTRO)"
    env -u ROS_HOME rosdep install --from-paths "$SIGN_HAND_ROOT" --ignore-src -y
  fi
}

sign_hand_install_deps() {
  local ros
  ros=$(sign_hand_opt_ros)
  if [ -n "$ros" ]; then
    sign_hand_install_rosdeps "$ros"
  else
    sign_hand_install_debs
  fi
}

sign_hand_install_debs() {
  local missing=()
  for p in "${SIGN_HAND_DEBS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  sign_hand_log "installing Debian packages: ${missing[*]}"
  sign_hand_sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive sign_hand_sudo apt-get install -y -qq "${missing[@]}"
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
  (cd "$SIGN_HAND_WS" && catkin_make -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" \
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
  sign_hand_install_deps
  sign_hand_build "$@"
}

# sign_hand_tools_env TOOL...: the offline tools' environment for the dataset and table scripts.
# Builds (and installs what the build needs) unless every named tool is already built, sources
# the workspace, and points the tools at this checkout's urdf/ and config/ (robot A's poses)
# whatever ROS_PACKAGE_PATH says.
sign_hand_tools_env() {
  local tool
  for tool in "$@"; do
    if [ ! -x "$SIGN_HAND_WS/devel/lib/sign_hand/$tool" ]; then
      sign_hand_setup
      break
    fi
  done
  set +u
  # shellcheck disable=SC1091
  source "$SIGN_HAND_WS/devel/setup.bash"
  set -u
  export SIGN_HAND_URDF_DIR="$SIGN_HAND_ROOT/urdf"
  export SIGN_HAND_CONFIG_DIR="$SIGN_HAND_ROOT/config"
}

# sign_hand_require_datasets NAME...: datasets/generated/NAME.csv (NAME.EXT when NAME has an
# extension), made by scripts/generate_datasets.sh when any of them is missing or empty.
sign_hand_require_datasets() {
  local name file
  for name in "$@"; do
    file="$name"
    [[ "$name" == *.* ]] || file="$name.csv"
    if [ ! -s "$SIGN_HAND_ROOT/datasets/generated/$file" ]; then
      sign_hand_log "datasets/generated/$file missing: generating the datasets"
      "$SIGN_HAND_ROOT/scripts/generate_datasets.sh"
      return
    fi
  done
}
