#!/usr/bin/python3
"""Mean episode reward against env steps (the paper's Figure 4) from a run folder.

    /usr/bin/python3 policy/train/plot_curve.py RUN_DIR [--out FILE.png] [--baseline EPISODES.csv]

--baseline: a `syncarm mc` episodes.csv (e.g. docs/results/dls/nominal_episodes.csv)
whose mean reward_sum is drawn as a line, the score to reach.
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def plot(run, out=None, window=32, baseline=None):
    rows = list(csv.DictReader(open(os.path.join(run, "episodes.csv"))))
    fig, ax = plt.subplots(figsize=(7, 4))
    for phase, colour in (("bc", "tab:orange"), ("ppo", "tab:blue")):
        sel = [r for r in rows if r["phase"].startswith(phase)]
        if not sel:
            continue
        x = [int(r["env_steps"]) for r in sel]
        y = [float(r["return"]) for r in sel]
        ax.plot(x, y, ".", color=colour, alpha=0.25, ms=3)
        avg = [sum(y[max(0, i - window + 1):i + 1]) / len(y[max(0, i - window + 1):i + 1]) for i in range(len(y))]
        label = "behaviour cloning (DAgger, DLS expert)" if phase == "bc" else "PPO"
        ax.plot(x, avg, color=colour, label="%s, mean of %d episodes" % (label, window))
    if baseline:
        b = [float(r["reward_sum"]) for r in csv.DictReader(open(baseline))]
        ax.axhline(sum(b) / len(b), color="tab:green", ls="--",
                   label="DLS baseline, mean of %d episodes (flight engine)" % len(b))
    # The agent step is the run's (summary.json, from the env module); older runs lack it.
    spath = os.path.join(run, "summary.json")
    step = json.load(open(spath)).get("agent_step_s") if os.path.exists(spath) else None
    ax.set_xlabel("environment steps" + (" (%g s each)" % step if step else ""))
    ax.set_ylabel("episode reward (Eq. 11-13, one episode)")
    ax.set_title("Average episode reward throughout training (cf. paper Fig. 4)")
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="lower right")
    fig.tight_layout()
    out = out or os.path.join(run, "reward.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("run")
    p.add_argument("--out")
    p.add_argument("--baseline")
    a = p.parse_args()
    print(plot(a.run, a.out, baseline=a.baseline))
