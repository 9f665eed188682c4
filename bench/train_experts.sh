#!/usr/bin/env bash
# Trains the PPO experts (make bench-learn; not CI): Hopper and Walker2d,
# 3 M environment steps each, two runs at once on the two cores. Each run
# writes bench/results/experts/TASK_sSEED/ (metrics.csv as it goes,
# expert.pt, result.yaml) and appends its final evaluation to
# bench/results/experts.csv. Finished runs are skipped, so the script can be
# restarted. With SHIP=1 each task's best run is copied to data/experts/.
#
#   bash bench/train_experts.sh            # seeds 0
#   SEEDS="0 1 2" SHIP=1 bash bench/train_experts.sh
#   HAIRL_TRAIN_EXPERT=/copy/train_expert HAIRL_LIBS=/copy/lib bash bench/train_experts.sh
#     (another build, as for bench/table1.sh)
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
[ -z "${HAIRL_LIBS:-}" ] || export LD_LIBRARY_PATH="$HAIRL_LIBS:$LD_LIBRARY_PATH"
tool="${HAIRL_TRAIN_EXPERT:-$ws/devel/lib/hairl/train_expert}"
out="$repo/bench/results"
mkdir -p "$out/experts"
csv="$out/experts.csv"
[ -f "$csv" ] || echo "task,seed,env_steps,seconds,steps_per_second,eval_mean,eval_std,eval_min,eval_max,target,met" > "$csv"
declare -A target=([hopper]=3000 [walker2d]=4000)

run() {
  local task=$1 seed=$2 dir="$out/experts/${1}_s$2"
  if [ -f "$dir/result.yaml" ]; then echo "skip $task seed $seed (done)"; return; fi
  # No rm: a stopped run goes on from its state.pt.
  "$tool" "$repo/config/expert_$task.yaml" "$dir" \
    --seed "$seed" --threads 1 >> "$dir.log" 2>&1
  local -A r
  while IFS=': ' read -r key value; do r[$key]=$value; done < "$dir/result.yaml"
  local met=no
  awk "BEGIN{exit !(${r[eval_mean]} >= ${target[$task]})}" && met=yes
  echo "$task,$seed,${r[env_steps]},${r[seconds]},${r[steps_per_second]},${r[eval_mean]},${r[eval_std]},${r[eval_min]},${r[eval_max]},${target[$task]},$met" >> "$csv"
  echo "$task seed $seed: ${r[eval_mean]} +- ${r[eval_std]} (target ${target[$task]}: $met)"
}

for seed in ${SEEDS:-0}; do
  run hopper "$seed" &
  run walker2d "$seed" &
  wait
done

if [ "${SHIP:-0}" = 1 ]; then
  mkdir -p "$repo/data/experts"
  for task in hopper walker2d; do
    best=$(awk -F, -v t="$task" '$1 == t && $6 > m {m = $6; s = $2} END {print s}' "$csv")
    [ -n "$best" ] || continue
    cp "$out/experts/${task}_s$best/expert.pt" "$repo/data/experts/$task.pt"
    echo "shipped data/experts/$task.pt (seed $best)"
  done
fi
