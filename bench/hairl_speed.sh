#!/usr/bin/env bash
# H-AIRL's speed on Hopper (not CI): for each thread count in THREADS
# (default "1 2": the environments' threads, see config/hairl.yaml),
# ITERATIONS (default 60) iterations of the default config from the shipped
# demos, alone on the machine; then the time per iteration split by phase
# (rollout, E-step, discriminator, posterior, PPO, evaluation), env
# steps/s, the projected time of the paper's 2,000 iterations x 4,096 steps
# (target: <= 30 minutes with 2 threads), and each count's speed-up over the
# first, in one run (this VM is noisy: compare ratios, not absolute times). The VM's cores
# are not always there: before and after the runs, two busy processes are
# timed against one ("cores available": 2.0 when both cores are), so a
# thread ratio can be read against what the machine gave. Appends to
# bench/results/hairl_speed.txt.
#
#   bash bench/hairl_speed.sh
#   THREADS="1 2 4" ITERATIONS=100 bash bench/hairl_speed.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cores_available() {  # two busy processes against one
  python3 - <<'PY'
import multiprocessing, time
def busy():
    total = 0
    for i in range(4_000_000):
        total += i * i
start = time.perf_counter(); busy(); one = time.perf_counter() - start
start = time.perf_counter()
procs = [multiprocessing.Process(target=busy) for _ in range(2)]
for p in procs: p.start()
for p in procs: p.join()
print(f"{2 * one / (time.perf_counter() - start):.2f}")
PY
}
cores_before=$(cores_available)
for threads in ${THREADS:-1 2}; do
  hairl_train "$repo/config/hairl.yaml" "$dir/run_$threads" \
    --demos "$repo/data/demos/hopper.bag" --iterations "${ITERATIONS:-60}" \
    --threads "$threads" > "$dir/log_$threads" 2>&1
done
cores_after=$(cores_available)
python3 - "$dir" "$cores_before" "$cores_after" ${THREADS:-1 2} <<'PY' | tee -a "$repo/bench/results/hairl_speed.txt"
import csv, sys, datetime
phases = ["rollout", "e_step", "discriminator", "posterior", "ppo", "evaluation"]
first = None
cores = f"cores available {sys.argv[2]} before, {sys.argv[3]} after"
for threads in sys.argv[4:]:
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/run_{threads}/metrics.csv")))
    mean = {p: sum(float(r["time_" + p]) for r in rows) / len(rows) for p in phases}
    per_iteration = float(rows[-1]["seconds"]) / len(rows)
    line = (f"{datetime.datetime.utcnow():%Y-%m-%dT%H:%MZ} hairl hopper, {len(rows)} iterations, "
            f"{threads} thread(s): {per_iteration:.3f} s/iteration "
            f"({float(rows[-1]['steps_per_second']):.0f} env steps/s) = "
            + ", ".join(f"{p} {mean[p]:.3f}" for p in phases)
            + f"; 2,000 iterations: {2000 * per_iteration / 60:.1f} min (target <= 30 with 2 threads)")
    if first is None:
        first = (per_iteration, mean["rollout"])
    else:
        line += (f"; speed-up over {sys.argv[4]} thread(s): iteration "
                 f"{first[0] / per_iteration:.2f} x, rollout {first[1] / mean['rollout']:.2f} x; {cores}")
    print(line)
PY
