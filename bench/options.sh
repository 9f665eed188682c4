#!/usr/bin/env bash
# Do options mean something? (not CI). H-AIRL on the patrol task (two
# sub-behaviours, invisible in the observation) from unlabelled demos of its
# scripted expert, config/hairl.yaml with 2 options, with and without the
# behaviour-cloning warm start, seeds 0-2; prints the agreement of the
# trained policy's Viterbi labels with the true sub-behaviours (target >= 0.9)
# and appends it to bench/results/options.txt.
#
#   ITERATIONS=200 bash bench/options.sh
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed 's/^  options: 4 /  options: 2 /' "$repo/config/hairl.yaml" > "$tmp/base.yaml"
sed 's/^bc_pretrain_epochs: [0-9]*/bc_pretrain_epochs: 0/' "$tmp/base.yaml" > "$tmp/cold.yaml"
sed 's/^bc_pretrain_epochs: [0-9]*/bc_pretrain_epochs: 60/' "$tmp/base.yaml" > "$tmp/warm.yaml"
for seed in ${SEEDS:-0 1 2}; do
  for start in cold warm; do
    "$ws/devel/lib/hairl/hairl_bench_options" "$tmp/$start.yaml" "$tmp/${start}_$seed" \
      --seed "$seed" --iterations "${ITERATIONS:-50}" &
  done
  wait
done | tee -a "$repo/bench/results/options.txt"
