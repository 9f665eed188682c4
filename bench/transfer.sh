#!/usr/bin/env bash
# Does a learned reward hold when the dynamics change? (not CI; hours.)
# AIRL's claim, tested on two tasks and a changed variant of each:
#   hopper  -> hopper_heavy_torso (the torso twice as heavy; the shipped
#              expert scores 442 there against 3,590), the shipped demos;
#   antgoal -> antgoal_disabled (AIRL's disabled ant: the back legs half as
#              long, their motors' gear 1; the antgoal expert scores 168 there
#              against 672), 10 episodes of bench/results/experts/antgoal_s1
#              recorded through record.launch into
#              bench/results/transfer_demos/antgoal.bag.
#
# 1. rewards, learned from the demos in the original task (reward.pt):
#    hairl_shaped and airl_shaped (config/hairl_shaped.yaml: AIRL's
#    state-only g(S[, Z, Z']) shaped by a potential, the form AIRL
#    transfers) and gail (config/reward_source.yaml, which hairl_shaped.yaml
#    starts from: on Hopper without the warm start); hairl
#    (config/hairl.yaml, Table I's settings) when SOURCES names it;
# 2. PPO from scratch on each learned reward (config/reward_ppo.yaml:
#    option_ppo on H-AIRL's, ppo on AIRL's and GAIL's), in the changed task
#    and, with CONTROL=1, as a control of the reward itself, in the original
#    one;
# 3. direct imitation: H-AIRL on the original demos in the changed task;
# 4. the policies of step 1, unchanged, in the changed task (20
#    deterministic episodes of hairl_evaluate --task, the report's seeds);
# 5. the true reward: PPO on the changed task's own reward with the task's
#    expert settings (config/expert_TASK.yaml), as many env steps as a PPO
#    run of step 2, the line a transferred reward is measured against
#    (AIRL's table has it too);
# 6. what each learned reward pays, in the original task: the mean learned
#    return of the demo episodes and of a robot that stands
#    (bench/results/transfer_demos/TASK_standing.bag, 3 episodes of a
#    policy that stands, where there is one), by hairl_reward eval, into
#    bench/results/transfer_rewards.csv. PPO from scratch learns to stand
#    first, so a reward that pays standing above the demos keeps it there.
#
# Runs resume where they stopped (finished ones are skipped); PARALLEL runs
# at once (default 2, one thread each). Every finished run or evaluation
# appends a row to bench/results/transfer.csv: the true return of its final
# policy over 20 deterministic episodes, in the task it trained in (steps 2,
# 3 and 5; step 5's best_eval_return is its best checkpoint's, on 10 fresh
# episodes) or in the changed task (step 4); bench/transfer_summary.py
# prints the table from it at the end.
#
#   bash bench/transfer.sh
#   TASKS=hopper SOURCES=hairl_shaped SEEDS=0 bash bench/transfer.sh
#   SEEDS=0 CONTROL=1 bash bench/transfer.sh
#   SEEDS=0 ITERATIONS=500 PPO_ITERATIONS=300 bash bench/transfer.sh
#     (a quicker look: ITERATIONS for the imitation runs, default
#     config/hairl.yaml's, 2,000 on hopper and its antgoal section's 150 on
#     antgoal and antgoal_disabled; PPO_ITERATIONS for PPO's, default
#     config/reward_ppo.yaml's 750)
#   HAIRL_TRAIN=/copy/hairl_train HAIRL_TRAIN_EXPERT=/copy/train_expert \
#     HAIRL_LIBS=/copy/lib bash bench/transfer.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
source "$(dirname "$0")/resumable_run.sh"
[ -z "${HAIRL_LIBS:-}" ] || export LD_LIBRARY_PATH="$HAIRL_LIBS:$LD_LIBRARY_PATH"
out="$repo/bench/results/transfer"
csv="$repo/bench/results/transfer.csv"
rewards_csv="$repo/bench/results/transfer_rewards.csv"
mkdir -p "$out"
[ -f "$csv" ] || echo "task,method,reward_from,seed,iterations,env_steps,seconds,final_mean,final_std,final_min,final_max,best_eval_return" > "$csv"
[ -f "$rewards_csv" ] || echo "task,reward_from,seed,demo_episodes,demo_learned_return,rank_correlation,standing_episodes,standing_learned_return" > "$rewards_csv"
tool="${HAIRL_TRAIN:-$ws/devel/bin/hairl_train}"
evaluate="$(dirname "$tool")/hairl_evaluate"
hairl_reward="$(dirname "$tool")/hairl_reward"
train_expert="${HAIRL_TRAIN_EXPERT:-$ws/devel/lib/hairl/train_expert}"
export out csv tool evaluate train_expert repo

# Per task: its changed variant and demos (demo steps and imitation budget:
# config/hairl.yaml's, with its task sections).
changed_of() { case $1 in hopper) echo hopper_heavy_torso ;; antgoal) echo antgoal_disabled ;; esac; }
demos_of() { case $1 in hopper) echo "$repo/data/demos/hopper.bag" ;; antgoal) echo "$repo/bench/results/transfer_demos/antgoal.bag" ;; esac; }
# Per reward source: its config and algo.
config_of() { case $1 in *_shaped) echo hairl_shaped ;; hairl) echo hairl ;; *) echo reward_source ;; esac; }
algo_of() { echo "${1%_shaped}"; }
export -f changed_of demos_of config_of algo_of

# A learned reward's run: TASK SOURCE SEED.
reward_run() {
  local task=$1 from=$2 seed=$3 name="$1_$2_s$3"
  resumable_run "$out/$name" "$repo/config/$(config_of "$from").yaml" --demos \
    "$(demos_of "$task")" --task "$task" --algo "$(algo_of "$from")" --seed "$seed" \
    --threads 1 ${ITERATIONS:+--iterations $ITERATIONS} > /dev/null || true
  echo "reward $name: $(result_value "$out/$name" final_mean 2>/dev/null || echo unfinished)"
}
# A run of step 2 or 3: NAME TASK METHOD REWARD_FROM SEED ARGS... Done once
# its row is in the csv (a run that finished without one gets it now).
use_run() {
  local name=$1 task=$2 method=$3 from=$4 seed=$5
  shift 5
  grep -q "^$task,$method,$from,$seed," "$csv" && { echo "skip $name (done)"; return; }
  local d="$out/$name"
  resumable_run "$d" "$@" --task "$task" --seed "$seed" --threads 1 || return 0
  echo "$task,$method,$from,$seed,$(result_value "$d" iterations),$(result_value "$d" env_steps),$(result_value "$d" seconds),$(result_value "$d" final_mean),$(result_value "$d" final_std),$(result_value "$d" final_min),$(result_value "$d" final_max),$(result_value "$d" best_eval_return)" >> "$csv"
  echo "done $name: $(result_value "$d" final_mean) +- $(result_value "$d" final_std)"
}
# Step 4: the policy of reward run TASK_SOURCE_sSEED in the changed task.
policy_row() {
  local task=$1 from=$2 seed=$3 d="$out/$1_$2_s$3" changed
  changed=$(changed_of "$task")
  [ -f "$d/result.yaml" ] || return 0
  grep -q "^$changed,policy_of_$from,$from,$seed," "$csv" && return 0
  local stats
  stats=$(evaluation_stats "$d/policy.pt" "$changed")
  echo "$changed,policy_of_$from,$from,$seed,,,,$stats," >> "$csv"
  echo "policy of $(basename "$d") in $changed: $stats (mean, std, min, max)"
}
# "mean,std,min,max" of POLICY's 20 deterministic episodes on TASK.
evaluation_stats() {
  # hairl_evaluate's last line: "20 deterministic episodes of P on T: M +- S (min A, max B)"
  "$evaluate" "$1" --episodes 20 --task "$2" | tail -n 1 |
    sed -E 's/.*: ([-0-9.]+) \+- ([-0-9.]+) \(min ([-0-9.]+), max ([-0-9.]+)\).*/\1,\2,\3,\4/'
}
# Step 5: PPO on the true reward of TASK's changed variant, SEED. A stopped
# run goes on from its state.pt when run again.
truth_run() {
  local task=$1 seed=$2 changed name
  changed=$(changed_of "$task")
  name="${changed}_true_reward_s$seed"
  grep -q "^$changed,ppo_true_reward,true,$seed," "$csv" && { echo "skip $name (done)"; return; }
  local iterations
  iterations=${PPO_ITERATIONS:-$(sed -n 's/^iterations: *\([0-9]*\).*/\1/p' "$repo/config/reward_ppo.yaml")}
  [[ $iterations =~ ^[1-9][0-9]*$ ]] || { echo "$name: PPO's iterations are '$iterations'; expected a positive integer (PPO_ITERATIONS or config/reward_ppo.yaml)" >&2; return 1; }
  # Its config beside it: the expert's, with the changed task.
  printf 'base: ../../../config/expert_%s.yaml\ntask: %s\n' "$task" "$changed" > "$out/$name.yaml"
  "$train_expert" "$out/$name.yaml" "$out/$name" --seed "$seed" --threads 1 \
    --steps $((iterations * 4096)) >> "$out/$name.log" 2>&1 || { echo "$name stopped: $out/$name.log"; return 0; }
  local d="$out/$name" stats
  stats=$(evaluation_stats "$d/last.pt" "$changed")
  echo "$changed,ppo_true_reward,true,$seed,$iterations,$(result_value "$d" env_steps),$(result_value "$d" seconds),$stats,$(result_value "$d" eval_mean)" >> "$csv"
  echo "done $name: $stats (mean, std, min, max; its best checkpoint $(result_value "$d" eval_mean))"
}
# Step 6: what reward run TASK_SOURCE_sSEED's reward pays the demos and a
# robot that stands. A report only: a failure is logged, not fatal. A row
# once written stays (a standing bag added later does not fill it in).
reward_row() {
  local task=$1 from=$2 seed=$3 d="$out/$1_$2_s$3"
  local standing="$repo/bench/results/transfer_demos/${task}_standing.bag"
  [ -f "$d/result.yaml" ] || return 0
  grep -q "^$task,$from,$seed," "$rewards_csv" && return 0
  local demos standing_stats=","
  demos=$(learned_stats "$d" "$(demos_of "$task")") ||
    { echo "reward of $(basename "$d"): hairl_reward eval failed on its demos" >&2; return 0; }
  if [ -f "$standing" ]; then
    standing_stats=$(learned_stats "$d" "$standing" | cut -d, -f1,2) ||
      { echo "reward of $(basename "$d"): hairl_reward eval failed on $standing" >&2; return 0; }
  fi
  echo "$task,$from,$seed,$demos,$standing_stats" >> "$rewards_csv"
  echo "reward of $(basename "$d"): demos, rank correlation, standing: $demos,$standing_stats"
}
# "episodes,mean learned return,rank correlation" of RUN's reward.pt on BAG
# (options decoded by the run's policy.pt; the correlation empty where
# hairl_reward eval gives none).
learned_stats() {
  # hairl_reward eval: a line "BAG#ID[@K] LENGTH LEARNED TRUE" per episode,
  # then "... rank correlation of learned and true returns: R".
  "$hairl_reward" eval "$1/reward.pt" "$2" |
    awk '$1 ~ /#[0-9]+(@[0-9]+)?$/ { sum += $3; n++ }
         /rank correlation of learned and true returns:/ { r = $NF }
         END { if (n == 0) exit 1; printf "%d,%.1f,%s", n, sum / n, r }'
}
# The job lines given, PARALLEL at once.
run_jobs() { printf '%s\n' "$@" | xargs -P "${PARALLEL:-2}" -L 1 bash -c '"$@"' _; }
export -f resumable_run result_value reward_run use_run policy_row evaluation_stats truth_run

tasks=${TASKS:-hopper antgoal}
for task in $tasks; do
  [ -n "$(changed_of "$task")" ] || { echo "TASKS: unknown task '$task'; expected hopper or antgoal" >&2; exit 2; }
done
sources=${SOURCES:-hairl_shaped airl_shaped gail}
seeds=${SEEDS:-0 1 2}
jobs=()
for seed in $seeds; do
  for task in $tasks; do
    for from in $sources; do jobs+=("reward_run $task $from $seed"); done
  done
done
run_jobs "${jobs[@]}"

jobs=()
for seed in $seeds; do
  for task in $tasks; do
    changed=$(changed_of "$task")
    for from in $sources; do
      d="$out/${task}_${from}_s$seed"
      [ -f "$d/result.yaml" ] || continue  # not learned yet
      algo=ppo
      [[ "$from" == hairl* ]] && algo=option_ppo
      for in_task in $changed $([ "${CONTROL:-0}" = 1 ] && echo "$task"); do
        jobs+=("use_run ${in_task}_${algo}_from_${from}_s$seed $in_task $algo $from $seed $repo/config/reward_ppo.yaml --algo $algo --reward $d/reward.pt${PPO_ITERATIONS:+ --iterations $PPO_ITERATIONS}")
      done
    done
    jobs+=("use_run ${changed}_hairl_s$seed $changed hairl_on_original_demos none $seed $repo/config/hairl.yaml --algo hairl --demos $(demos_of "$task")${ITERATIONS:+ --iterations $ITERATIONS}")
  done
done
run_jobs "${jobs[@]}"

for seed in $seeds; do
  for task in $tasks; do
    for from in $sources; do
      policy_row "$task" "$from" "$seed"
      reward_row "$task" "$from" "$seed"
    done
  done
done

jobs=()
for seed in $seeds; do
  for task in $tasks; do jobs+=("truth_run $task $seed"); done
done
run_jobs "${jobs[@]}"

python3 "$repo/bench/transfer_summary.py" "$csv" "$rewards_csv"
