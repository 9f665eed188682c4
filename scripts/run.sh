#!/usr/bin/env bash
# make run: the simulator with a short scripted demo (until the trainer
# exists). For each task: sim.launch in the background, then sim_demo drives
# it through ~reset/~step and reports what happened.
set -euo pipefail
source "$(dirname "$0")/env.sh"
# A master of our own on a free port, so that a running roscore is left alone.
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
mkdir -p "$ROS_HOME"
for task in ${TASKS:-hopper walker2d ant}; do
  roslaunch -p "$port" hairl sim.launch task:="$task" use_sim_time:=false \
    > "$ROS_HOME/run_$task.log" 2>&1 &
  launch=$!
  until rosparam get /run_id > /dev/null 2>&1; do sleep 0.2; done
  rosrun hairl sim_demo || { kill -INT $launch; wait $launch || true; tail -n 30 "$ROS_HOME/run_$task.log"; exit 1; }
  kill -INT $launch
  wait $launch || true
done
echo "make run: the simulator node ran the scripted demo on each task (logs in $ROS_HOME)."
