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
import sys

from mc_runs import CAMPAIGNS, PUBLIC_KEY, ROOT, command_line, mc_binary, run_campaign


def guidance_options(guidance):
    if guidance == "dls":
        return ["--guidance", "dls"]
    return ["--guidance", "policy", "--image", os.path.join(ROOT, "policy/images", guidance + ".img"),
            "--public", PUBLIC_KEY]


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
    mc = mc_binary()
    lines = ["| guidance | campaign | episodes | contacts | min clearance, cm (min / p1 / median) "
             "| closest (part vs body) | success |", "|---|---|---:|---:|---|---|---:|"]
    for g in a.guidance:
        for c in a.campaign:
            out = os.path.join(a.out, g, c)
            wall = run_campaign(mc, a, c, out, guidance_options(g))
            with open(os.path.join(out, "summary.json")) as f:
                lines.append(row(g, c, json.load(f)))
            print(lines[-1] + (" (%.0f s)" % wall if wall else ""), flush=True)
    text = ("Collision truth, %d episodes per campaign, master seed %d (`%s`)\n\n" %
            (a.episodes, a.seed, command_line("collision_table.py")) + "\n".join(lines) + "\n")
    with open(os.path.join(a.out, "collision_table.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
