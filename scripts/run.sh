#!/usr/bin/env bash
# make run (until the trainer exists): the simulator on each task driven by
# scripted controllers, then the shipped experts deployed in it.
set -euo pipefail
source "$(dirname "$0")/env.sh"
# A master of our own on a free port, so that a running roscore is left alone.
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
mkdir -p "$ROS_HOME"
launch=
trap '[ -n "$launch" ] && kill -INT $launch 2>/dev/null; wait 2>/dev/null || true' EXIT

# Starts `roslaunch hairl ARGS...` in the background and waits for its master.
start() {
  roslaunch -p "$port" hairl "$@" > "$ROS_HOME/run_${1%.launch}.log" 2>&1 &
  launch=$!
  until rosparam get /run_id > /dev/null 2>&1; do sleep 0.2; done
}
stop() {
  kill -INT $launch
  wait $launch || true
  launch=
}

for task in ${TASKS:-hopper walker2d ant}; do
  start sim.launch task:="$task" use_sim_time:=false
  rosrun hairl sim_demo
  stop
done
for task in hopper walker2d; do
  echo "expert data/experts/$task.pt deployed (deploy.launch, lockstep):"
  start deploy.launch task:="$task" use_sim_time:=false
  rosrun hairl watch_episodes _episodes:=3
  stop
done
echo "make run: the simulator ran scripted controllers on each task and the shipped experts (logs in $ROS_HOME)."
