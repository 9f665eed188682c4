#!/usr/bin/env bash
# make bench: simulation and deployment speed on Hopper, in one run: raw
# MuJoCo, Env and EnvBatch (ratios to raw MuJoCo; AntPush's too), ROS lockstep, policy
# inference latency and the deployed sim <-> policy loop. Writes the tables
# to bench/results/bench.txt too.
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
out="$repo/bench/results"
mkdir -p "$out" "$ROS_HOME"
steps=${BENCH_STEPS:-20000}
rate_file=$(mktemp)
{
  echo "# $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(nproc) cores"
  rosrun hairl hairl_bench "$repo/models" --task hopper --steps "$steps" --raw-rate-file "$rate_file"
  raw_env_rate=$(cat "$rate_file")
  echo
  rosrun hairl hairl_bench "$repo/models" --task antpush --steps "$((steps / 5))"
  echo
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI="http://127.0.0.1:$port"
  # No /clock and no subscribers but the benchmark: the lockstep path itself.
  roslaunch -p "$port" hairl sim.launch task:=hopper use_sim_time:=false \
    > "$ROS_HOME/bench_sim.log" 2>&1 &
  launch=$!
  trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null || true' EXIT
  until rosparam get /run_id > /dev/null 2>&1; do sleep 0.2; done
  rosrun hairl hairl_bench_ros _steps:=5000 _raw_env_rate:="$raw_env_rate"
  kill -INT $launch; wait $launch || true
  sleep 3  # let the nodes' shutdown finish before timing microseconds
  echo
  rosrun hairl hairl_bench_policy --calls 20000
  echo
  rosrun hairl hairl_bench_workers "$repo/config/hairl.yaml" "$repo/models"
  echo
  rosrun hairl hairl_bench_demos --steps 1000000
  echo
  roslaunch -p "$port" hairl deploy.launch task:=hopper use_sim_time:=false \
    > "$ROS_HOME/bench_deploy.log" 2>&1 &
  launch=$!
  until rosparam get /run_id > /dev/null 2>&1; do sleep 0.2; done
  rosrun hairl hairl_bench_ros _mode:=deploy _steps:=5000
} | tee "$out/bench.txt"
rm -f "$rate_file"
