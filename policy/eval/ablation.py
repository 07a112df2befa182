#!/usr/bin/python3
"""Markdown table of training runs side by side at equal env steps (the
ablation of docs/results/policy), from each run folder's progress.csv and
config.json.

    /usr/bin/python3 policy/eval/ablation.py --steps 448000 784000 -- NAME=RUN_DIR [NAME=RUN_DIR ...]

Per run and step count: the mean return and success rate of the last 64
training episodes (stochastic policy) at the first PPO iteration at or past
that many env steps, and the wall time it took; '-' where the run stopped
earlier. The settings column lists what differs from ppo.py's defaults (the
paper's configuration).
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "train"))
import ppo_args  # noqa: E402

IGNORED = {"out", "config", "build_dir", "quiet", "resume", "total_steps", "time_limit_s", "keep_every_s"}


def differences(cfg):
    defaults = vars(ppo_args.parse(["--out", "x"]))
    diff = ["%s %s" % (k.replace("_", "-"), cfg[k]) for k in sorted(cfg)
            if k not in IGNORED and k in defaults and cfg[k] != defaults[k]]
    return ", ".join(diff) or "paper (ppo.py defaults)"


def at_steps(prog, steps):
    for r in prog:
        if int(r["ppo_steps"]) >= steps:
            return r
    return None


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--steps", type=int, nargs="+", required=True)
    p.add_argument("runs", nargs="+", help="NAME=RUN_DIR")
    a = p.parse_args()
    head = "| run | settings (vs the paper's) |" + "".join(
        " return / success at %.2f M steps [wall s] |" % (s / 1e6) for s in a.steps) + " last iteration |"
    print(head)
    print("|" + " --- |" * (head.count("|") - 1))
    for item in a.runs:
        name, run = item.split("=", 1)
        cfg = json.load(open(os.path.join(run, "config.json")))["args"]
        prog = list(csv.DictReader(open(os.path.join(run, "progress.csv"))))
        cells = []
        for s in a.steps:
            r = at_steps(prog, s)
            cells.append("-" if r is None else "%.2f / %.0f %% [%.0f]" % (
                float(r["mean_return_64"]), 100 * float(r["success_rate_64"]), float(r["wall_s"])))
        last = prog[-1]
        cells.append("%.2f M steps, %.0f s: %.2f / %.0f %%" % (int(last["ppo_steps"]) / 1e6, float(last["wall_s"]),
                                                             float(last["mean_return_64"]),
                                                             100 * float(last["success_rate_64"])))
        print("| %s | %s | %s |" % (name, differences(cfg), " | ".join(cells)))


if __name__ == "__main__":
    main()
