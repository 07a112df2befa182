#!/usr/bin/python3
"""The collision table (issue 28, "Must show"): contacts and minimum clearance per
guidance and campaign, from the simulator's collision truth (sim/collision).

    collision_table.py --out DIR [--episodes 500] [--seed 8675309] [--jobs 2]
                       [--guidance dls ppo-s1 ppo-bc-s1] [--campaign nominal ...]

Runs `syncarm-mc` (SYNCARM_BUILD, default build/default) for each guidance
(`dls`, or a shipped image policy/images/NAME.img) and campaign into
DIR/NAME/CAMPAIGN (a campaign whose summary.json is already there is read, not run
again), then writes DIR/collision_table.md and prints it: contacts (episodes a
contact ended), the per-episode minimum clearance (min / p1 / median over the
episodes, cm), the part and body of the campaign's closest approach, and the success
rate at the flight table's gate.
"""
import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CAMPAIGNS = ["nominal", "spin-error", "large-target", "mismatch"]


def run_campaign(mc, guidance, campaign, a, out):
    if os.path.exists(os.path.join(out, "summary.json")):
        return 0.0
    cmd = [mc, "--campaign", campaign, "--episodes", str(a.episodes), "--seed", str(a.seed),
           "--jobs", str(a.jobs), "--series", "0", "--out", out]
    if guidance == "dls":
        cmd += ["--guidance", "dls"]
    else:
        cmd += ["--guidance", "policy", "--image", os.path.join(ROOT, "policy/images", guidance + ".img"),
                "--public", os.path.join(ROOT, "tests/data/keys/policy_test.pub")]
    t = time.time()
    with open(out + ".log", "w") as log:
        subprocess.run(cmd, check=True, stdout=log, stderr=subprocess.STDOUT)
    return time.time() - t


def row(guidance, campaign, s):
    c = s["min_clearance_m"]
    cm = lambda v: "%.2f" % (100.0 * v)  # noqa: E731
    return ("| %s | %s | %d | %d | %s / %s / %s | %s vs %s | %.1f %% |" %
            (guidance, campaign, s["episodes"], s["terminated_collision"], cm(c["min"]), cm(c["p1"]),
             cm(c["median"]), c["closest_part"], c["closest_body"], 100.0 * s["success_rate"]))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True)
    p.add_argument("--episodes", type=int, default=500)
    p.add_argument("--seed", type=int, default=8675309)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--guidance", nargs="+", default=["dls", "ppo-s1", "ppo-bc-s1"])
    p.add_argument("--campaign", nargs="+", default=CAMPAIGNS)
    a = p.parse_args()
    mc = os.path.join(os.environ.get("SYNCARM_BUILD", os.path.join(ROOT, "build/default")), "bin/syncarm-mc")
    if not os.access(mc, os.X_OK):
        print(f"collision_table: {mc} is not built (toolchain/syncarm build)", file=sys.stderr)
        return 1
    lines = ["| guidance | campaign | episodes | contacts | min clearance, cm (min / p1 / median) "
             "| closest (part vs body) | success |", "|---|---|---:|---:|---|---|---:|"]
    for g in a.guidance:
        for c in a.campaign:
            out = os.path.join(a.out, g, c)
            os.makedirs(os.path.dirname(out), exist_ok=True)
            wall = run_campaign(mc, g, c, a, out)
            with open(os.path.join(out, "summary.json")) as f:
                lines.append(row(g, c, json.load(f)))
            print(lines[-1] + (" (%.0f s)" % wall if wall else ""), flush=True)
    text = ("Collision truth, %d episodes per campaign, master seed %d (`%s`)\n\n" %
            (a.episodes, a.seed, " ".join(["policy/eval/collision_table.py"] + sys.argv[1:])) + "\n".join(lines) + "\n")
    with open(os.path.join(a.out, "collision_table.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
