#!/usr/bin/env bash
# What moving rollouts over ROS costs (not CI; about 3 minutes alone): the
# same H-AIRL Hopper run, ITERATIONS (default 30) iterations of
# config/hairl.yaml, in-process with 2 threads (two slices side by side)
# and through `train.launch workers:=2` (each slice in a rollout_worker
# node on this machine: the job's bytes out, the rollout's back, over
# loopback TCP). On the same 2 cores the rollout phases differ by the
# moving: making and encoding jobs, ROS's copies, decoding the results.
# Both runs give the same rows (the rostest checks that); this compares
# their time_rollout. Appends to bench/results/workers_speed.txt.
#
#   bash bench/workers_speed.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
iterations=${ITERATIONS:-30}
hairl_train "$repo/config/hairl.yaml" "$dir/in_process" \
  --demos "$repo/data/demos/hopper.bag" --iterations "$iterations" \
  --threads 2 > "$dir/in_process.log" 2>&1
# A master of its own, so a running ROS graph is left alone.
export ROS_MASTER_URI=http://localhost:11397
roslaunch -p 11397 hairl train.launch output:="$dir/workers" \
  iterations:="$iterations" workers:=2 video:=false eval_episodes:=2 \
  > "$dir/workers.log" 2>&1
python3 - "$dir" "$iterations" <<'PY' | tee -a "$repo/bench/results/workers_speed.txt"
import csv, sys, datetime
def rollout(run):
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/{run}/metrics.csv")))
    return sum(float(r["time_rollout"]) for r in rows) / len(rows), len(rows)
local, n = rollout("in_process")
workers, m = rollout("workers")
assert n == m == int(sys.argv[2]), (n, m)
print(f"{datetime.datetime.utcnow():%Y-%m-%dT%H:%MZ} hairl hopper, {n} iterations: "
      f"rollout {local:.3f} s in-process (2 threads), {workers:.3f} s on 2 local "
      f"rollout workers: {workers / local:.2f} x, {workers - local:.3f} s per "
      f"iteration moving 2 slices")
PY
