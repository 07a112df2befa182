#!/usr/bin/python3
"""Training runs side by side (issue 29's seeds): env steps, wall time, where it
went (env, policy inference, PPO update, the trainer waiting for rollouts) and
the snapshot that select_by_flying.py picked, from each run's own summary.json,
config.json, selection.json and flown.csv.

    training_table.py NAME=RUN_DIR [NAME=RUN_DIR ...]

Prints a Markdown table. The env and inference run in the rollout thread while
the update runs (ppo.py's overlap), so the parts add up to more than the wall.
"""
import argparse
import csv
import json
import os


def picked(run):
    """The selected snapshot's name, wall time and env steps, as select_by_flying.py flew it (flown.csv)."""
    name = json.load(open(os.path.join(run, "selection.json")))["checkpoint"]
    row = next(r for r in csv.DictReader(open(os.path.join(run, "flown.csv"))) if r["checkpoint"] == name)
    return name, float(row["wall_s"]), int(row["ppo_steps"])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", help="NAME=RUN_DIR")
    a = p.parse_args()
    print("| run | seed | env steps | wall, s | env / inference / update / waiting, s | env steps/s overall "
          "| episodes | picked by flying (wall, steps) |")
    print("|" + " --- |" * 8)
    for item in a.runs:
        name, run = item.split("=", 1)
        s = json.load(open(os.path.join(run, "summary.json")))
        seed = json.load(open(os.path.join(run, "config.json")))["args"]["seed"]
        t = s["timers_s"]
        ck, wall, steps = picked(run)
        print("| %s | %d | %.2f M | %.0f | %.0f / %.0f / %.0f / %.0f | %.0f | %d | `%s` (%.0f s, %.2f M) |" % (
            name, seed, s["ppo_steps"] / 1e6, s["wall_s"], t["env"], t["policy"], t["update"], t.get("wait", 0.0),
            s["env_steps_per_s_overall"], s["episodes"], ck, wall, steps / 1e6))


if __name__ == "__main__":
    main()
