#!/usr/bin/python3
"""The goals table of issue 29: each guidance flown by the flight engine on every
campaign at the paper's gate (5 cm / 5 deg / 30 s) and at the tight one (2 cm / 2 deg).

    gates_table.py --out DIR [--episodes 500] [--seed 8675309] [--jobs 2]
                   [--campaign nominal spin-error large-target mismatch nav-noise]
                   [--large-target-radius-m 1.0] -- NAME=IMAGE|dls [NAME=IMAGE|dls ...]

Runs `syncarm-mc` (SYNCARM_BUILD, default build/default) into
DIR/<name>/<campaign>-<gate>/ (a run whose summary.json exists is read, not run
again); the gate is the flight table's success row (gate_config.sh). Writes
DIR/gates_table.md and prints it: per guidance and campaign, the success rate at
each gate, the mean first entry and longest inside at the paper's gate, contacts
and the smallest clearance. large-target counts only the episodes whose goal lies
within --large-target-radius-m of the face's centre (the goal's "up to 1.0 m").
The gate only scores: both gates fly the same episodes to the bit (the state
hashes agree), so a campaign given as CAMPAIGN:GATE (e.g. spin-error:2cm2deg)
runs that gate alone; a gate not run shows as "-", and contacts and clearance
come from whichever ran.
"""
import argparse
import csv
import json
import math
import os

from mc_runs import CAMPAIGNS, PUBLIC_KEY, command_line, gate_config, mc_binary, run_campaign

GATES = {"5cm5deg": (0.05, 5.0), "2cm2deg": (0.02, 2.0)}


def gate_configs(out):
    return {g: gate_config(os.path.join(out, "gate-" + g), p, d) for g, (p, d) in GATES.items()}


def campaign_gates(item):
    """CAMPAIGN or CAMPAIGN:GATE -> (campaign, the gates to run)."""
    campaign, _, gate = item.partition(":")
    if gate and gate not in GATES:
        raise SystemExit("gates_table.py: unknown gate %r in %r (known: %s)" % (gate, item, ", ".join(GATES)))
    return campaign, [gate] if gate else list(GATES)


def episodes(out, campaign, radius):
    rows = list(csv.DictReader(open(os.path.join(out, "episodes.csv"))))
    if campaign == "large-target":
        rows = [r for r in rows if math.hypot(float(r["grasp_x_m"]), float(r["grasp_y_m"])) <= radius]
    return rows


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def figures(rows):
    entered = [float(r["first_entry_s"]) for r in rows if float(r["first_entry_s"]) >= 0]
    return {"n": len(rows), "success": mean([int(r["success"]) for r in rows]), "first_entry": mean(entered),
            "longest": mean([float(r["longest_inside_s"]) for r in rows]),
            "contacts": sum(int(r["terminated_collision"]) for r in rows),
            "min_clearance": min((float(r["min_clearance_m"]) for r in rows), default=float("nan"))}


def cell(fig, key, form, scale=1):
    """One table cell of a gate's figures, "-" for a gate not run."""
    return "-" if fig is None else form % (scale * fig[key])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    p.add_argument("--episodes", type=int, default=500)
    p.add_argument("--seed", type=int, default=8675309)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--campaign", nargs="+", default=CAMPAIGNS)
    p.add_argument("--large-target-radius-m", type=float, default=1.0)
    p.add_argument("guidance", nargs="+", help="NAME=IMAGE or NAME=dls")
    a = p.parse_args()
    mc, configs = mc_binary(), gate_configs(a.out)
    lines = ["Made by `%s` (%d episodes per campaign, seed %d; large-target: goals within %.1f m)." % (
        command_line("gates_table.py"), a.episodes, a.seed, a.large_target_radius_m), "",
        "| guidance | campaign | episodes | success 5 cm / 5 deg | success 2 cm / 2 deg | first entry mean, s "
        "| longest inside mean, s | contacts | min clearance, cm |", "|" + " --- |" * 9]
    table = {}
    for item in a.guidance:
        name, what = item.split("=", 1)
        opts = (["--guidance", "dls"] if what == "dls" else
                ["--guidance", "policy", "--image", what, "--public", PUBLIC_KEY])
        for c, gates in map(campaign_gates, a.campaign):
            f = {}
            for g in gates:
                out = os.path.join(a.out, name, "%s-%s" % (c, g))
                run_campaign(mc, a, c, out, opts + ["--config", configs[g]])
                f[g] = figures(episodes(out, c, a.large_target_radius_m))
            wide, tight, any_gate = f.get("5cm5deg"), f.get("2cm2deg"), next(iter(f.values()))
            table.setdefault(name, {})[c] = f
            lines.append("| %s | %s | %d | %s | %s | %s | %s | %d | %.2f |" % (
                name, c, any_gate["n"], cell(wide, "success", "%.1f %%", 100),
                cell(tight, "success", "%.1f %%", 100), cell(wide, "first_entry", "%.1f"),
                cell(wide, "longest", "%.1f"), any_gate["contacts"], 100 * any_gate["min_clearance"]))
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "gates_table.md"), "w").write(text)
    json.dump(table, open(os.path.join(a.out, "gates_table.json"), "w"), indent=2)
    print(text, end="")


if __name__ == "__main__":
    main()
