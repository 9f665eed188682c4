#!/usr/bin/env bash
# AntPush's composed expert, end to end (not CI: hours on 2 cores). Every
# step is skipped when its result exists, and the long one resumes, so the
# script can be stopped and rerun at will:
#  1. the AntGoal skill: train_expert config/expert_antgoal.yaml into
#     bench/results/experts/antgoal_sSEED/ (state.pt after every evaluation;
#     a rerun goes on from it);
#  2. the composed expert (compose_antpush_expert) and its evaluation: 100
#     deterministic AntPush episodes, success rate and return overall and
#     per start region (bench/antpush_starts.py) into
#     bench/results/experts/antpush_sSEED/;
#  3. with SHIP=1: data/experts/antpush.pt, and data/demos/antpush.bag
#     recorded through record.launch (EPISODES whole episodes, 34 by
#     default: about 11,500 steps, at least the 10,000 the reference uses),
#     BZ2-compressed, its figures in bench/results/experts/antpush_demos.txt.
#
# The skill kept is the best of its AntGoal evaluations; that is not the
# best for AntPush (seed 2: 99 % success at 1.64 M steps, 66 % at 4.1 M),
# so what shipped was chosen by AntPush evaluations (bench/results/README.md).
#
#   bash bench/antpush_expert.sh                # seed 0
#   SEED=1 bash bench/antpush_expert.sh
#   SHIP=1 EPISODES=34 bash bench/antpush_expert.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
seed=${SEED:-0}
skill="$repo/bench/results/experts/antgoal_s$seed"
out="$repo/bench/results/experts/antpush_s$seed"
mkdir -p "$skill" "$out"

if [ ! -f "$skill/result.yaml" ]; then
  train_expert "$repo/config/expert_antgoal.yaml" "$skill" --seed "$seed" \
    >> "$skill.log" 2>&1
fi
echo "skill: $(tr '\n' ' ' < "$skill/result.yaml")"

if [ ! -f "$out/result.yaml" ]; then
  compose_antpush_expert "$skill/expert.pt" "$out/expert.pt"
  hairl_evaluate "$out/expert.pt" --episodes 100 --seed 7 \
    --bag "$out/evaluation.bag" > "$out/evaluation.txt"
  tail -n 1 "$out/evaluation.txt"
  /usr/bin/python3 "$repo/bench/antpush_starts.py" "$out/evaluation.bag" \
    "$out/result.yaml.tmp"
  mv "$out/result.yaml.tmp" "$out/result.yaml"
  rm -f "$out/evaluation.bag"
fi
cat "$out/result.yaml"

if [ "${SHIP:-0}" = 1 ]; then
  cp "$out/expert.pt" "$repo/data/experts/antpush.pt"
  bag="$repo/data/demos/antpush.bag"
  rm -f "$bag"
  roslaunch hairl record.launch task:=antpush \
    episodes:="${EPISODES:-34}" bag:="$bag" seed:=0 > "$out/record.log" 2>&1
  rosbag compress --bz2 -q "$bag" > /dev/null && rm -f "${bag%.bag}.orig.bag"
  /usr/bin/python3 "$repo/bench/antpush_starts.py" "$bag" \
    | tee "$repo/bench/results/experts/antpush_demos.txt"
fi
