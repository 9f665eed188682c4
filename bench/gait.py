#!/usr/bin/env python3
"""How two experts' gaits differ: statistics of demo bags' steps.

    python3 bench/gait.py STEPS.csv [STEPS.csv ...]

Each CSV is `hairl_demos info BAG --csv STEPS.csv`'s (episode, step, option,
reward, observation..., action...), of a planar walker (hopper, walker2d:
observation qpos[1:] then qvel). Prints per file: forward speed, hops per
second (upward crossings of the torso's vertical speed through 0), the
torso's mean height and angle, each leg joint's mean angle and range, and
the mean |action|.
"""
import csv
import os
import statistics
import sys

DT = 0.008  # seconds per step (frame skip 4 of 0.002)


def summarise(path):
    rows = list(csv.reader(open(path)))
    header, steps = rows[0], rows[1:]
    obs = [i for i, name in enumerate(header) if name.startswith("obs")]
    act = [i for i, name in enumerate(header) if name.startswith("act")]
    qpos = (len(obs) - 1) // 2  # qpos[1:] has one fewer than qvel
    joints = qpos - 2  # after z and the torso angle
    col = lambda k: [float(r[obs[k]]) for r in steps]
    x_speed = col(qpos)
    z_speed = col(qpos + 1)
    episodes = [r[0] for r in steps]
    hops = sum(1 for t in range(1, len(steps))
               if episodes[t] == episodes[t - 1] and z_speed[t - 1] < 0 <= z_speed[t])
    out = {
        "steps": len(steps),
        "forward speed (m/s)": statistics.mean(x_speed),
        "hops per second": hops / (len(steps) * DT),
        "torso height": statistics.mean(col(0)),
        "torso angle": statistics.mean(col(1)),
        "mean |action|": statistics.mean(abs(float(r[i])) for r in steps for i in act),
    }
    for j in range(joints):
        values = col(2 + j)
        out[f"joint {j} mean, range"] = (statistics.mean(values),
                                         max(values) - min(values))
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    summaries = [(p, summarise(p)) for p in sys.argv[1:]]
    keys = list(summaries[0][1].keys())
    names = [os.path.splitext(os.path.basename(p))[0] for p, _ in summaries]
    print("| quantity | " + " | ".join(names) + " |")
    print("| --- |" + " --- |" * len(summaries))
    for k in keys:
        cells = []
        for _, s in summaries:
            v = s[k]
            cells.append(f"{v[0]:.3f}, {v[1]:.3f}" if isinstance(v, tuple)
                         else (str(v) if isinstance(v, int) else f"{v:.3f}"))
        print(f"| {k} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
