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
#     recorded through record.launch (EPISODES whole episodes, at least
#     10,000 steps), its figures in bench/results/experts/antpush_demos.txt.
#
#   bash bench/antpush_expert.sh                # seed 0
#   SEED=1 bash bench/antpush_expert.sh
#   SHIP=1 EPISODES=60 bash bench/antpush_expert.sh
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
    episodes:="${EPISODES:-60}" bag:="$bag" seed:="$seed" > "$out/record.log" 2>&1
  /usr/bin/python3 "$repo/bench/antpush_starts.py" "$bag" \
    | tee "$repo/bench/results/experts/antpush_demos.txt"
fi
