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


lmo_log() { printf '[laser_moving_obstacles] %s\n' "$*" >&2; }

# Runs apt-get as root, or through sudo.
lmo_apt_get() {
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { lmo_log "need root or sudo to run apt-get $*"; return 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "$@"
}

# The Debian packages of package.xml's dependencies (scripts/lib/debian_packages.py), and what
# building takes besides; Debian's python3 reads package.xml, so it comes first.
lmo_debian_packages() {
  if [ ! -x /usr/bin/python3 ]; then
    { lmo_apt_get update -qq && lmo_apt_get install -y -qq --no-install-recommends python3; } >&2
  fi
  /usr/bin/python3 "$LMO_REPO/scripts/lib/debian_packages.py" "$LMO_REPO/package.xml"
}

lmo_install_dependencies() {
  local packages missing=()
  local pkg
  packages=$(lmo_debian_packages) || { lmo_log "cannot read the dependencies of package.xml"; return 1; }
  for pkg in $packages; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  lmo_log "installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  lmo_apt_get update -qq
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
  lmo_apt_get install -y -qq --no-install-recommends "${available[@]}"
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
