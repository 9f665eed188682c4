#!/usr/bin/env python3
"""Table I from bench/results/table1.csv: final deterministic return,
mean +- std over seeds (and its share of the demos' mean return), per task,
demo source and algorithm (markdown); for tasks with a goal (AntPush) the
success rate too, and for hierarchical policies on tasks with stages the
share of steps whose option matches the stage, mean +- std over seeds."""
import csv
import statistics
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1] if len(sys.argv) > 1 else
                                "bench/results/table1.csv")))
runs = defaultdict(list)
successes = defaultdict(list)
agreements = defaultdict(list)
demos = defaultdict(list)
for r in rows:
    key = (r["task"], r["demos"])
    runs[key + (r["algo"],)].append(float(r["final_mean"]))
    if r.get("final_success_rate"):
        successes[key + (r["algo"],)].append(
            100 * float(r["final_success_rate"]))
    if r.get("final_option_agreement"):
        agreements[key + (r["algo"],)].append(
            100 * float(r["final_option_agreement"]))
    demos[key].append(float(r["demo_return"]))
algos = ["hairl", "option_airl", "hgail", "option_gail", "gail", "airl", "bc",
         "hbc"]
present = [a for a in algos if any(k[2] == a for k in runs)]
print("| task (demos) | demos | " + " | ".join(present) + " |")
print("| --- | --- | " + " | ".join("---" for _ in present) + " |")
for key in sorted(demos):
    demo = statistics.mean(demos[key])
    cells = []
    for a in present:
        v = runs.get(key + (a,), [])
        if not v:
            cells.append("")
        elif len(v) == 1:
            cells.append(f"{v[0]:.1f} ({100 * v[0] / demo:.1f} %; 1 seed)")
        else:
            mean = statistics.mean(v)
            cells.append(f"{mean:.1f} +- {statistics.pstdev(v):.1f} "
                         f"({100 * mean / demo:.1f} %"
                         + ("" if len(v) == 3 else f"; {len(v)} seeds") + ")")
        for label, figures in (("success", successes), ("options", agreements)):
            s = figures.get(key + (a,), [])
            if s:
                spread = f" +- {statistics.pstdev(s):.1f}" if len(s) > 1 else ""
                cells[-1] += f"; {label} {statistics.mean(s):.1f}{spread} %"
    print(f"| {key[0]} ({key[1]}) | {demo:.1f} | " + " | ".join(cells) + " |")
