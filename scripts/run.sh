#!/usr/bin/env bash
# make run: H-AIRL on Hopper from the shipped demos through train.launch, at
# a smoke budget (ITERATIONS, default 200: about 5.5 minutes on 2 cores,
# where the policy measured above half the demos' return on seeds 0, 1 and 2
# before the rollout slices; the
# paper's protocol is train.launch's default 2,000), ending in the
# evaluation table, a video and a still of the learned policy in its
# options' colours, and the paths of the checkpoint, metrics and curve.
set -euo pipefail
source "$(dirname "$0")/env.sh"
# A master of our own on a free port, so that a running roscore is left alone.
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
mkdir -p "$ROS_HOME"
output="$(realpath -m "$ROS_HOME/../runs")/make_run"
rm -rf "$output"  # this script's own scratch run
roslaunch -p "$port" hairl train.launch iterations:="${ITERATIONS:-200}" \
  output:="$output" ${RUN_ARGS:-}
test -f "$output/result.yaml" || { echo "make run: the run did not finish" >&2; exit 1; }
video="$output/final.mp4"
if [ -f "$video" ]; then
  # The still: the video's middle frame.
  half=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$video" |
    awk '{print $1 / 2}')
  ffmpeg -loglevel error -y -ss "$half" -i "$video" -frames:v 1 "$output/final.png"
  echo "make run: video $video, still $output/final.png"
fi
echo "make run: done (the paper's protocol: roslaunch hairl train.launch)"
