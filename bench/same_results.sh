#!/usr/bin/env bash
# Does a change leave results alone? (not CI; about 40 minutes alone.)
#
#   bash bench/same_results.sh record DIR    # before the change
#   bash bench/same_results.sh compare DIR   # after it: same rows, same weights?
#
# Its short form is a test (Tools.EveryAlgoGivesItsRecordedResults):
#   ITERATIONS=10 EXPERT_STEPS=20480 bash bench/same_results.sh \
#     compare test/data/same_results_short
#
# Runs hairl_train for every algo (Hopper, seed 0, the shipped demos,
# ITERATIONS, default 150: every phase runs many times; ppo and option_ppo
# on the rewards the airl and hairl runs learned) and train_expert
# (Hopper, seed 0, EXPERT_STEPS, default 204,800), THREADS (default 1) each
# (results do not depend on it, so any count compares). record
# keeps, per run, its metrics rows without the time columns and the sha256 of
# every checkpoint but state.pt (which holds the seconds spent); compare runs
# the same commands into a fresh folder and names each run that differs.
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
[ $# -eq 2 ] && { [ "$1" = record ] || [ "$1" = compare ]; } || {
  echo "usage: bash bench/same_results.sh record|compare DIR" >&2; exit 2; }
mode=$1 dir=$2
algos="hairl option_airl hgail option_gail gail airl bc hbc"
reward_algos="option_ppo ppo"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A run's fingerprint: rows without time columns, and checkpoint hashes.
fingerprint() {
  python3 - "$1/metrics.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
keep = [i for i, name in enumerate(rows[0])
        if name not in ("seconds", "steps_per_second") and not name.startswith("time_")]
for row in rows:
    print(",".join(row[i] for i in keep))
PY
  (cd "$1" && for f in *.pt; do [ "$f" = state.pt ] || sha256sum "$f"; done)
}

run_all() {  # into $1
  local out=$1
  for algo in $algos; do
    "$ws/devel/bin/hairl_train" "$repo/config/hairl.yaml" "$out/$algo" \
      --demos "$repo/data/demos/hopper.bag" --task hopper --algo "$algo" \
      --seed 0 --threads "${THREADS:-1}" --iterations "${ITERATIONS:-150}" > "$out/$algo.log" 2>&1 &
    # Two at a time on the 2 cores.
    [ "$(jobs -r | wc -l)" -lt 2 ] || wait -n
  done
  "$ws/devel/bin/train_expert" "$repo/config/expert_hopper.yaml" "$out/expert" \
    --seed 0 --threads "${THREADS:-1}" --steps "${EXPERT_STEPS:-204800}" > "$out/expert.log" 2>&1 &
  wait
  # PPO on the rewards learned above: option_ppo on hairl's, ppo on airl's.
  for algo in $reward_algos; do
    local source=hairl
    [ "$algo" = ppo ] && source=airl
    "$ws/devel/bin/hairl_train" "$repo/config/hairl.yaml" "$out/$algo" \
      --reward "$out/$source/reward.pt" --task hopper --algo "$algo" \
      --seed 0 --threads "${THREADS:-1}" --iterations "${ITERATIONS:-150}" > "$out/$algo.log" 2>&1 &
  done
  wait
}

if [ "$mode" = record ]; then
  mkdir -p "$dir"
  run_all "$work"
  for run in $algos expert $reward_algos; do fingerprint "$work/$run" > "$dir/$run.txt"; done
  echo "recorded $(echo $algos expert $reward_algos | wc -w) runs in $dir"
else
  run_all "$work"
  differ=0
  for run in $algos expert $reward_algos; do
    if fingerprint "$work/$run" | cmp -s - "$dir/$run.txt"; then
      echo "same    $run"
    else
      echo "DIFFERS $run"; differ=1
      fingerprint "$work/$run" | diff "$dir/$run.txt" - | head -n 4 || true
    fi
  done
  exit $differ
fi
