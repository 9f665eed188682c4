#!/usr/bin/env bash
# H-AIRL's speed on Hopper (not CI): ITERATIONS (default 60) iterations of
# the default config from the shipped demos, alone on the machine, then the
# time per iteration split by phase (rollout, E-step, discriminator,
# posterior, PPO, evaluation), env steps/s and the projected time of the
# paper's 2,000 iterations x 4,096 steps (target: <= 60 minutes). Appends
# one line to bench/results/hairl_speed.txt.
#
#   bash bench/hairl_speed.sh
#   THREADS=2 ITERATIONS=100 bash bench/hairl_speed.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$ws/devel/bin/hairl_train" "$repo/config/hairl.yaml" "$dir/run" \
  --demos "$repo/data/demos/hopper.bag" --iterations "${ITERATIONS:-60}" \
  --threads "${THREADS:-1}" > "$dir/log" 2>&1
python3 - "$dir/run/metrics.csv" "${THREADS:-1}" <<'PY' | tee -a "$repo/bench/results/hairl_speed.txt"
import csv, sys, datetime
rows = list(csv.DictReader(open(sys.argv[1])))
phases = ["rollout", "e_step", "discriminator", "posterior", "ppo", "evaluation"]
mean = {p: sum(float(r["time_" + p]) for r in rows) / len(rows) for p in phases}
last = rows[-1]
per_iteration = float(last["seconds"]) / len(rows)
print(f"{datetime.datetime.utcnow():%Y-%m-%dT%H:%MZ} hairl hopper, {len(rows)} iterations, "
      f"{sys.argv[2]} thread(s): {per_iteration:.3f} s/iteration "
      f"({float(last['steps_per_second']):.0f} env steps/s) = "
      + ", ".join(f"{p} {mean[p]:.3f}" for p in phases)
      + f"; 2,000 iterations: {2000 * per_iteration / 60:.1f} min (target <= 60)")
PY
