#!/usr/bin/env bash
# Does a learned reward hold when the dynamics change? (not CI; hours.)
# AIRL's claim, tested on Hopper and its variant hopper_heavy_torso (the
# torso twice as heavy; the shipped expert falls there: 442 against 3,590):
#
# 1. rewards: H-AIRL, H-AIRL with a state-only f(S, Z, Z')
#    (config/hairl_state_only.yaml), AIRL (flat) and GAIL learn from the
#    shipped Hopper demos in hopper (config/hairl.yaml, Table I's settings),
#    writing reward.pt;
# 2. PPO from scratch on each learned reward (config/reward_ppo.yaml:
#    option_ppo on H-AIRL's, ppo on AIRL's and GAIL's), in the changed task
#    and, as a control of the reward itself, in hopper;
# 3. direct imitation: H-AIRL on the original demos in the changed task;
# 4. the policies of step 1, unchanged, in the changed task (20
#    deterministic episodes of hairl_evaluate --task, the report's seeds).
#
# Runs resume where they stopped (finished ones are skipped); PARALLEL runs
# at once (default 2, one thread each). Each finished run of 2 and 3 appends
# a row to bench/results/transfer.csv (true return of its final policy, 20
# deterministic episodes, in the task it trained in).
#
#   bash bench/transfer.sh
#   SEEDS=0 ITERATIONS=500 PPO_ITERATIONS=300 bash bench/transfer.sh
#     (a quicker look: ITERATIONS for the imitation runs, PPO_ITERATIONS for
#     PPO's, default config/reward_ppo.yaml's 750)
#   HAIRL_TRAIN=/copy/hairl_train HAIRL_LIBS=/copy/lib bash bench/transfer.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
source "$(dirname "$0")/resumable_run.sh"
[ -z "${HAIRL_LIBS:-}" ] || export LD_LIBRARY_PATH="$HAIRL_LIBS:$LD_LIBRARY_PATH"
out="$repo/bench/results/transfer"
csv="$repo/bench/results/transfer.csv"
changed=hopper_heavy_torso
mkdir -p "$out"
[ -f "$csv" ] || echo "task,method,reward_from,seed,iterations,env_steps,seconds,final_mean,final_std,final_min,final_max,best_eval_return" > "$csv"
tool="${HAIRL_TRAIN:-$ws/devel/bin/hairl_train}"
evaluate="$(dirname "$tool")/hairl_evaluate"
export out csv tool evaluate repo changed

# A learned reward's run: NAME CONFIG ALGO SEED.
reward_run() {
  resumable_run "$out/$1" "$repo/config/$2.yaml" --demos \
    "$repo/data/demos/hopper.bag" --task hopper --algo "$3" --seed "$4" \
    --threads 1 ${ITERATIONS:+--iterations $ITERATIONS} > /dev/null || true
  echo "reward $1: $(result_value "$out/$1" final_mean 2>/dev/null || echo unfinished)"
}
# A run of step 2 or 3: NAME TASK METHOD REWARD_FROM SEED ARGS...
use_run() {
  local name=$1 task=$2 method=$3 from=$4 seed=$5
  shift 5
  [ -f "$out/$name/result.yaml" ] && { echo "skip $name (done)"; return; }
  resumable_run "$out/$name" "$@" --task "$task" --seed "$seed" --threads 1 || return 0
  local d="$out/$name"
  echo "$task,$method,$from,$seed,$(result_value "$d" iterations),$(result_value "$d" env_steps),$(result_value "$d" seconds),$(result_value "$d" final_mean),$(result_value "$d" final_std),$(result_value "$d" final_min),$(result_value "$d" final_max),$(result_value "$d" best_eval_return)" >> "$csv"
  echo "done $name: $(result_value "$d" final_mean) +- $(result_value "$d" final_std)"
}
# Step 4: the policy of reward run NAME evaluated in the changed task.
policy_row() {
  local name=$1 method=$2 seed=$3 d="$out/$1"
  [ -f "$d/result.yaml" ] || return 0
  grep -q "^$changed,policy_of_$method,$method,$seed," "$csv" && return 0
  local line
  line=$("$evaluate" "$d/policy.pt" --episodes 20 --task "$changed" | tail -n 1)
  # "20 deterministic episodes of P on T: M +- S (min A, max B)"
  local stats
  stats=$(sed -E 's/.*: ([-0-9.]+) \+- ([-0-9.]+) \(min ([-0-9.]+), max ([-0-9.]+)\).*/\1,\2,\3,\4/' <<< "$line")
  echo "$changed,policy_of_$method,$method,$seed,,,,$stats," >> "$csv"
  echo "policy of $name in $changed: $line"
}
export -f resumable_run result_value reward_run use_run policy_row

seeds=${SEEDS:-0 1 2}
jobs=()
for seed in $seeds; do
  for algo in hairl airl gail; do jobs+=("reward_run hopper_${algo}_s$seed hairl $algo $seed"); done
  jobs+=("reward_run hopper_hairl_state_only_s$seed hairl_state_only hairl $seed")
done
printf '%s\n' "${jobs[@]}" | xargs -P "${PARALLEL:-2}" -L 1 bash -c '"$@"' _

jobs=()
for seed in $seeds; do
  for from in hairl hairl_state_only airl gail; do
    reward="$out/hopper_${from}_s$seed/reward.pt"
    [ -f "$out/hopper_${from}_s$seed/result.yaml" ] || continue  # not learned yet
    algo=ppo
    [[ "$from" == hairl* ]] && algo=option_ppo
    for task in $changed hopper; do
      jobs+=("use_run ${task}_${algo}_from_${from}_s$seed $task $algo $from $seed $repo/config/reward_ppo.yaml --algo $algo --reward $reward ${PPO_ITERATIONS:+--iterations $PPO_ITERATIONS}")
    done
  done
  jobs+=("use_run ${changed}_hairl_s$seed $changed hairl_on_original_demos none $seed $repo/config/hairl.yaml --algo hairl --demos $repo/data/demos/hopper.bag ${ITERATIONS:+--iterations $ITERATIONS}")
done
printf '%s\n' "${jobs[@]}" | xargs -P "${PARALLEL:-2}" -L 1 bash -c '"$@"' _

for seed in $seeds; do
  for from in hairl hairl_state_only airl gail; do policy_row "hopper_${from}_s$seed" "$from" "$seed"; done
done
