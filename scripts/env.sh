# Sourced by the scripts: the ROS environment of the workspace in .ws/.
# Debian's ROS lives in /usr; pyenv's python3 (first on PATH on some
# machines) lacks catkin_pkg, so /usr/bin goes first.
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="$repo/.ws"
export PATH="/usr/bin:$PATH"
export ROS_HOME="$ws/ros_home"   # logs stay in the workspace, not in ~/.ros
export OPENBLAS_NUM_THREADS=1
if [ -f "$ws/devel/setup.bash" ]; then
  # setup.bash is not clean under `set -u`.
  set +u
  # shellcheck disable=SC1091
  source "$ws/devel/setup.bash"
  set -u
fi
