#!/usr/bin/env python3
"""AntPush episodes of a bag by start region: success rate and return.

    python3 bench/antpush_starts.py EPISODES.bag [RESULT.yaml]

Reads a demonstration bag (hairl_evaluate --bag, record.launch), assigns
each episode to the start region nearest its first observation's (x, y)
(the reset places the ant within +-2 of (0, 0), (-8, 0) or (-8, 8)), counts
an episode as a success when its last reward holds the goal's +100 (no
other step earns more than a few units), and prints and optionally writes
the figures, overall and per region (whole episodes only). With option labels in the bag (the
composed expert's stages) it also counts the steps per option.
"""
import collections
import math
import sys

import rosbag

STARTS = {"start (0, 0)": (0.0, 0.0), "start (-8, 0)": (-8.0, 0.0),
          "start (-8, 8)": (-8.0, 8.0)}
GOAL_BONUS = 50.0  # the last reward of a success is about 100


def episodes(path):
    by_id = collections.OrderedDict()
    options = collections.Counter()
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["observation", "action"]):
            if topic == "action":
                if msg.option >= 0:
                    options[msg.option] += 1
                continue
            by_id.setdefault(msg.episode, []).append(msg)
    return by_id, options


def main():
    by_id, options = episodes(sys.argv[1])
    rows = []
    for steps in by_id.values():
        first, last = steps[0], steps[-1]
        if not (last.terminated or last.truncated):
            continue  # the recording stopped mid-episode: not a whole one
        x, y = first.observation[0], first.observation[1]
        region = min(STARTS, key=lambda k: math.hypot(x - STARTS[k][0],
                                                      y - STARTS[k][1]))
        ret = sum(s.reward for s in steps[1:])
        rows.append((region, ret, last.reward >= GOAL_BONUS, len(steps) - 1))
    lines = []

    def summary(name, group):
        n = len(group)
        returns = [r[1] for r in group]
        mean = sum(returns) / n
        std = math.sqrt(sum((r - mean) ** 2 for r in returns) / n)
        rate = sum(r[2] for r in group) / n
        length = sum(r[3] for r in group) / n
        lines.append("%s: episodes %d, success_rate %.3f, return_mean %.2f, "
                     "return_std %.2f, length_mean %.1f"
                     % (name, n, rate, mean, std, length))

    summary("all", rows)
    for region in STARTS:
        group = [r for r in rows if r[0] == region]
        if group:
            summary(region, group)
    steps = sum(r[3] for r in rows)
    lines.append("steps: %d" % steps)
    if options:
        lines.append("option_steps: {%s}" % ", ".join(
            "%d: %d" % (k, options[k]) for k in sorted(options)))
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as out:
            for line in lines:
                key, value = line.split(": ", 1)
                out.write('"%s": "%s"\n' % (key, value))


if __name__ == "__main__":
    main()
