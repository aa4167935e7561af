# Shared set-up for scripts/demo, scripts/test and scripts/benchmark (sourced, not run).
# Installs the Debian packages that are missing, links the checkout into a catkin workspace
# outside the tree and builds it. Idempotent: a second run installs nothing and rebuilds only
# what changed.

set -euo pipefail

# Debian's ROS lives under /usr; a pyenv or venv python3 earlier on PATH has no ROS modules.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:${PATH}
unset PYTHONPATH || true

LMO_REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
LMO_SHARED=${LMO_SHARED:-$(cd "$LMO_REPO/.." && pwd)/shared}
# One workspace per checkout, outside it, so tools that walk the tree never loop through the link.
LMO_WS=${LMO_WS:-${XDG_CACHE_HOME:-$HOME/.cache}/laser_moving_obstacles/ws-$(printf '%s' "$LMO_REPO" | md5sum | cut -c1-12)}
export LMO_REPO LMO_SHARED LMO_WS

LMO_DEBIAN_PACKAGES=(
  catkin ros-core-dev ros-message-generation ros-message-runtime libroscpp-dev
  libnodelet-dev libnodeletlib-dev libnodeletlib-tools pluginlib-dev libtf2-ros-dev libtf2-eigen-dev
  libtf2-geometry-msgs-dev libtf2-msgs-dev tf2-tools libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libvisualization-msgs-dev libdiagnostic-updater-dev libdynamic-reconfigure-config-init-mutex-dev
  python3-dynamic-reconfigure librosbag-dev python3-rospy python3-rosbag python3-roslaunch
  python3-rostest python3-rosunit python3-sensor-msgs python3-nav-msgs python3-geometry-msgs
  python3-visualization-msgs python3-tf2-ros python3-rosgraph-msgs python3-tf2-msgs python3-diagnostic-msgs python3-rosnode python3-rosgraph libgtest-dev
  libmrpt-slam-dev libmrpt-maps-dev libmrpt-obs-dev libnanoflann-dev libeigen3-dev
  python3-numpy python3-scipy python3-matplotlib python3-yaml python3-pytest catkin-lint
  libbenchmark-dev python3-setuptools python3-rospkg rosbash rviz cmake g++ make
)

lmo_log() { printf '[laser_moving_obstacles] %s\n' "$*" >&2; }

lmo_install_dependencies() {
  local missing=()
  local pkg
  for pkg in "${LMO_DEBIAN_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  lmo_log "installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { lmo_log "need root or sudo to install: ${missing[*]}"; return 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  # A package this Debian release does not have is reported, not fatal: the build then says what
  # it lacks.
  local available=()
  for pkg in "${missing[@]}"; do
    if apt-cache show "$pkg" >/dev/null 2>&1; then
      available+=("$pkg")
    else
      lmo_log "warning: Debian package $pkg is not available on this release ($(cat /etc/debian_version 2>/dev/null))"
    fi
  done
  [ ${#available[@]} -eq 0 ] && return 0
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${available[@]}"
}

# Makes the catkin workspace $1 build this checkout.
lmo_link_source() {
  mkdir -p "$1/src"
  local link="$1/src/laser_moving_obstacles"
  if [ "$(readlink "$link" 2>/dev/null || true)" != "$LMO_REPO" ]; then
    rm -f "$link"
    ln -s "$LMO_REPO" "$link"
  fi
}

lmo_build() {
  lmo_link_source "$LMO_WS"
  lmo_log "building in $LMO_WS"
  (cd "$LMO_WS" && catkin_make -DCMAKE_BUILD_TYPE=Release -j"$(nproc)" "$@" >"$LMO_WS/build.log" 2>&1) || {
    tail -n 60 "$LMO_WS/build.log" >&2
    lmo_log "build failed, full log: $LMO_WS/build.log"
    return 1
  }
}

lmo_source_workspace() {
  export ROS_HOME=${ROS_HOME:-$LMO_WS/ros_home}
  mkdir -p "$ROS_HOME"
  # roslaunch and rostest reach their own servers by the machine's name; where that name does not
  # resolve (a container or chroot without it in /etc/hosts) they fail with "Unable to contact my
  # own server". The local name always resolves.
  if [ -z "${ROS_HOSTNAME:-}" ] && [ -z "${ROS_IP:-}" ] && ! getent hosts "$(hostname)" >/dev/null 2>&1; then
    lmo_log "the host name $(hostname) does not resolve: using ROS_HOSTNAME=localhost"
    export ROS_HOSTNAME=localhost
  fi
  # setup.bash reads unset variables.
  set +u
  # shellcheck disable=SC1091
  source "$LMO_WS/devel/setup.bash"
  set -u
}

lmo_setup() {
  lmo_install_dependencies
  lmo_build "$@"
  lmo_source_workspace
}
