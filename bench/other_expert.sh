#!/usr/bin/env bash
# H-AIRL on demos of another expert (not CI; hours): the defaults were tuned
# on demos of the shipped experts, so a second expert per task (PPO seed 1:
# `SEEDS=1 bash bench/train_experts.sh`, bench/results/experts/TASK_s1/)
# records 10 episodes through record.launch, and H-AIRL learns from them
# with the unchanged config/hairl.yaml (3 seeds, Table I's demo steps and
# budget). Resumable like bench/table1.sh, whose runs these are: folders in
# bench/results/table1_other_expert/, rows in table1_other_expert.csv; the
# two experts' gaits side by side (bench/gait.py) in
# bench/results/other_expert/TASK_gait.md.
#
#   bash bench/other_expert.sh
#   TASKS=hopper SEEDS=0 bash bench/other_expert.sh
#   HAIRL_TRAIN=/copy/hairl_train HAIRL_LIBS=/copy/lib bash bench/other_expert.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
demos="$repo/bench/results/other_expert"
mkdir -p "$demos"
for task in ${TASKS:-hopper walker2d}; do
  expert="$repo/bench/results/experts/${task}_s1/expert.pt"
  [ -f "$expert" ] || { echo "no second $task expert: SEEDS=1 bash bench/train_experts.sh" >&2; exit 1; }
  if [ ! -f "$demos/$task.bag" ]; then
    echo "recording 10 episodes of $expert"
    roslaunch hairl record.launch task:="$task" checkpoint:="$expert" \
      episodes:=10 bag:="$demos/$task.bag" > "$demos/$task.record.log" 2>&1
    rosbag compress -q --bz2 "$demos/$task.bag" && rm -f "$demos/$task.orig.bag"
  fi
  if [ ! -f "$demos/${task}_gait.md" ]; then
    # How the gaits differ: the shipped expert's demos against these.
    hairl_demos info "$repo/data/demos/$task.bag" --csv "$demos/${task}_shipped.csv" > /dev/null
    hairl_demos info "$demos/$task.bag" --csv "$demos/${task}_other.csv" > "$demos/$task.info.txt"
    python3 "$repo/bench/gait.py" "$demos/${task}_shipped.csv" "$demos/${task}_other.csv" > "$demos/${task}_gait.md"
    rm -f "$demos/${task}_shipped.csv" "$demos/${task}_other.csv"
  fi
  cat "$demos/${task}_gait.md"
done
TABLE=table1_other_expert DEMOS_DIR="$demos" REFERENCE=0 ALGOS=hairl TASKS="${TASKS:-hopper walker2d}" \
  bash "$repo/bench/table1.sh"
