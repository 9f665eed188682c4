#!/usr/bin/env python3
"""The transfer table from bench/results/transfer.csv: per changed task, each
method's true return there (final policy, 20 deterministic episodes), mean
+- std over seeds with the seeds' own figures (markdown). Methods: PPO on a
learned reward (by source), direct imitation of the original demos, the
source runs' own policies unchanged, and PPO on the true reward. With a
second file (bench/results/transfer_rewards.csv), what each learned reward
pays the demos and a robot that stands, per seed."""
import csv
import statistics
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1] if len(sys.argv) > 1 else
                                "bench/results/transfer.csv")))
rewards_file = sys.argv[2] if len(sys.argv) > 2 else \
    "bench/results/transfer_rewards.csv"
results = defaultdict(dict)
for r in rows:
    results[(r["task"], r["method"], r["reward_from"])][int(r["seed"])] = \
        float(r["final_mean"])


def label(method, source):
    if method in ("ppo", "option_ppo"):
        return f"{method} on {source}'s reward"
    if method == "hairl_on_original_demos":
        return "H-AIRL on the original demos"
    if method.startswith("policy_of_"):
        return f"{source}'s own policy, unchanged"
    if method == "ppo_true_reward":
        return "PPO on the true reward"
    return method


print("| task | method | mean +- std over seeds | seeds |")
print("| --- | --- | --- | --- |")
for (task, method, source), by_seed in sorted(results.items()):
    values = list(by_seed.values())
    spread = (f"{statistics.mean(values):.1f} +- "
              f"{statistics.pstdev(values):.1f}" if len(values) > 1
              else f"{values[0]:.1f}")
    seeds = ", ".join(f"{s}: {v:.1f}" for s, v in sorted(by_seed.items()))
    print(f"| {task} | {label(method, source)} | {spread} | {seeds} |")

try:
    reward_rows = list(csv.DictReader(open(rewards_file)))
except FileNotFoundError:
    reward_rows = []
if reward_rows:
    print()
    print("| task | reward of | seed | learned return of a demo episode "
          "(rank correlation with the true) | of a robot that stands |")
    print("| --- | --- | --- | --- | --- |")
    for r in sorted(reward_rows, key=lambda r: (r["task"], r["reward_from"],
                                                int(r["seed"]))):
        standing = r["standing_learned_return"] or "-"
        print(f"| {r['task']} | {r['reward_from']} | {r['seed']} | "
              f"{float(r['demo_learned_return']):.1f} "
              f"({r['rank_correlation']}) | {standing} |")
