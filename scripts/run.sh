#!/usr/bin/env bash
# make run: H-AIRL on Hopper from the shipped demos through train.launch, at a
# short budget (ITERATIONS, default 40: about a minute), ending in the
# evaluation table and the paths of the checkpoint, metrics and curve.
# The full protocol is train.launch's default 2000 iterations.
set -euo pipefail
source "$(dirname "$0")/env.sh"
# A master of our own on a free port, so that a running roscore is left alone.
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
mkdir -p "$ROS_HOME"
output="$(realpath -m "$ROS_HOME/../runs")/make_run"
rm -rf "$output"  # this script's own scratch run
roslaunch -p "$port" hairl train.launch iterations:="${ITERATIONS:-40}" \
  output:="$output" ${RUN_ARGS:-}
test -f "$output/result.yaml" || { echo "make run: the run did not finish" >&2; exit 1; }
echo "make run: done (full protocol: roslaunch hairl train.launch)"
