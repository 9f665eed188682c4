#!/usr/bin/env bash
# The paper's Table I rebuilt by hairl (not CI; many hours): H-AIRL,
# Option-AIRL, H-GAIL, Option-GAIL, GAIL and BC on Hopper (1,000 demo steps)
# and Walker2d (5,000), 3 seeds each, 2,000 iterations, from the shipped
# demos (TASKS=antpush: AntPush, 10,000 demo steps, with success rates); plus H-AIRL on Hopper from the H-AIRL authors' own demonstrations
# when ../shared/reference/hierairl/ is there.
#
# A run can be stopped (a signal, a machine shutdown), so the script picks
# up where it stopped: finished runs (result.yaml) are skipped, unfinished
# ones resume from their last checkpoint. Two single-threaded runs go at once
# on the 2 cores. Each finished run appends one row to
# bench/results/table1.csv; bench/table1_summary.py turns it into the
# README's table.
#
#   bash bench/table1.sh                          # everything
#   TASKS=hopper ALGOS=hairl SEEDS="0 1 2" bash bench/table1.sh
#   ITERATIONS=50 bash bench/table1.sh            # a quick look
#   TABLE=table1_i2000 ITERATIONS=2000 TASKS=antpush ALGOS=hairl \
#     bash bench/table1.sh    # another budget: its own folder and CSV
#   TABLE=table1_other_expert DEMOS_DIR=DIR bash bench/table1.sh
#     (demos DIR/TASK.bag instead of data/demos/TASK.bag: bench/other_expert.sh;
#     REFERENCE=0 leaves out the runs on the authors' Hopper demos)
#   TABLE=table1_candidate CONFIG=FILE.yaml bash bench/table1.sh
#     (a candidate config instead of config/hairl.yaml, in its own folder)
#   HAIRL_TRAIN=/copy/hairl_train HAIRL_LIBS=/copy/lib bash bench/table1.sh
#     (another build: a copy of hairl_train and its libhairl_*.so keeps long
#     runs going while the workspace is rebuilt; HAIRL_LIBS goes before the
#     workspace's devel/lib, which sourcing it puts first)
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
source "$(dirname "$0")/resumable_run.sh"
[ -z "${HAIRL_LIBS:-}" ] || export LD_LIBRARY_PATH="$HAIRL_LIBS:$LD_LIBRARY_PATH"
table=${TABLE:-table1}  # another name keeps another budget's runs apart
out="$repo/bench/results/$table"
csv="$repo/bench/results/$table.csv"
mkdir -p "$out"
[ -f "$csv" ] || echo "task,demos,algo,seed,iterations,env_steps,seconds,demo_return,final_mean,final_std,final_min,final_max,best_eval_return,final_success_rate,final_option_agreement" > "$csv"
tool="${HAIRL_TRAIN:-$ws/devel/bin/hairl_train}"
config="$(realpath "${CONFIG:-$repo/config/hairl.yaml}")"
declare -A demo_steps=([hopper]=1000 [walker2d]=5000 [antpush]=10000)

# One run: NAME TASK ALGO SEED DEMO_BAG.
run() {
  local name=$1 task=$2 algo=$3 seed=$4 bag=$5 dir="$out/$1"
  [ -f "$dir/result.yaml" ] && { echo "skip $name (done)"; return; }
  resumable_run "$dir" "$config" --demos "$bag" --task "$task" \
    --algo "$algo" --seed "$seed" --demo-steps "${demo_steps[$task]}" \
    --threads "$threads" ${ITERATIONS:+--iterations $ITERATIONS} || return 0
  local -A r
  while IFS=': ' read -r key value; do r[$key]=$value; done < "$dir/result.yaml"
  echo "$task,$(basename "$bag" .bag),$algo,$seed,${r[iterations]},${r[env_steps]},${r[seconds]},${r[demo_return]},${r[final_mean]},${r[final_std]},${r[final_min]},${r[final_max]},${r[best_eval_return]},${r[final_success_rate]:-},${r[final_option_agreement]:-}" >> "$csv"
  echo "done $name: ${r[final_mean]} +- ${r[final_std]} (demos ${r[demo_return]})"
}
export -f run resumable_run
# The runs side by side share the cores.
threads=$(( $(nproc) / ${PARALLEL:-2} ))
[ "$threads" -ge 1 ] || threads=1
export out csv tool config repo threads
export demo_steps_hopper=${demo_steps[hopper]} demo_steps_walker2d=${demo_steps[walker2d]} demo_steps_antpush=${demo_steps[antpush]}

# H-AIRL first on every task (with the reference demos), the comparison set
# after: the figures the issue sets targets for come first.
reference="$repo/../shared/reference/hierairl/Hopper-v2_sample.torch"
jobs=()
for algo in ${ALGOS:-hairl option_airl hgail option_gail gail bc}; do
  for task in ${TASKS:-hopper walker2d}; do
    for seed in ${SEEDS:-0 1 2}; do
      jobs+=("${task}_${algo}_s$seed $task $algo $seed ${DEMOS_DIR:-$repo/data/demos}/$task.bag")
    done
  done
  if [ "$algo" = hairl ] && [ "${REFERENCE:-1}" = 1 ] && [ -f "$reference" ] && [[ " ${TASKS:-hopper} " == *" hopper "* ]]; then
    bag="$out/reference_hopper.bag"
    [ -f "$bag" ] || hairl_import "$reference" "$bag" --task hopper > /dev/null
    for seed in ${SEEDS:-0 1 2}; do
      jobs+=("hopper_reference_hairl_s$seed hopper hairl $seed $bag")
    done
  fi
done
printf '%s\n' "${jobs[@]}" | xargs -P "${PARALLEL:-2}" -L 1 bash -c \
  'declare -A demo_steps=([hopper]=$demo_steps_hopper [walker2d]=$demo_steps_walker2d [antpush]=$demo_steps_antpush); run "$@"' _
python3 "$repo/bench/table1_summary.py" "$csv"
