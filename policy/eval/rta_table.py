#!/usr/bin/python3
"""The run-time assurance tables (issue 28, "Must show"): faulty policies with RTA off
and on, and the shipped policy's switches per campaign.

    rta_table.py --out DIR [--episodes 500] [--seed 8675309] [--jobs 2]
                 [--faulty random sign-flip noise ignore] [--ignore-image IMG]
                 [--shipped ppo-s1] [--campaign nominal spin-error large-target mismatch]

Runs `syncarm-mc --rta off|on` (SYNCARM_BUILD, default build/default) into
DIR/<policy>/<campaign>-rta-<off|on> (a campaign whose summary.json exists is read, not
run again). The faulty policies (nominal campaign): `random` and `sign-flip`, the images
of faulty_images.py (made into DIR/images when missing); `noise`, the shipped network
with --policy-noise 0.5; `ignore`, --ignore-image (a policy trained with a teacher that
ignores the stand-off: policy/train/train_ignore.sh). The shipped policy: every campaign.
Writes DIR/rta_table.md and prints it.

A switch is *false* when the same episode without the guard (same seed, same bits up to
the first switch) stayed inside the envelope the guard defends: no contact, its true
clearance never below the keep-out margin, no joint beyond the guard's joint margin, no
singular termination.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

from mc_runs import CAMPAIGNS, PUBLIC_KEY, ROOT, command_line, mc_binary, run_campaign


def table_value(key):
    """A row of the shipped flight table (fsw/config/flight.cfg), as a float."""
    for line in open(os.path.join(ROOT, "fsw/config/flight.cfg")):
        f = line.split()
        if len(f) == 2 and f[0] == key:
            return float(f[1])
    raise SystemExit("flight.cfg has no " + key)


def policy_options(image, noise, rta):
    o = ["--guidance", "policy", "--image", image, "--public", PUBLIC_KEY, "--rta", rta]
    return o + (["--policy-noise", str(noise)] if noise else [])


def load(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "episodes.csv")) as f:
        e = {int(r["episode"]): r for r in csv.DictReader(f)}
    return s, e


def left_envelope(r, keep_out, joint_margin_deg):
    return (r["terminated_collision"] == "1" or float(r["min_clearance_m"]) < keep_out or
            float(r["min_joint_margin_deg"]) < joint_margin_deg or r["terminated_singular"] == "1")


def first_entry(eps):
    v = [float(r["first_entry_s"]) for r in eps.values() if float(r["first_entry_s"]) >= 0]
    return sum(v) / len(v) if v else -1.0


def faulty_row(name, rta, s, e):
    c = s["min_clearance_m"]
    g = s["rta"]
    return ("| %s | %s | %d | %d | %.2f / %.2f / %.2f | %.1f %% | %.1f | %d | %d | %.1f %% |" %
            (name, rta, s["terminated_collision"], s["joint_limit_episodes"], 100 * c["min"], 100 * c["p1"],
             100 * c["median"], 100 * s["success_rate"], s["first_entry_mean_s"], g["switched_episodes"],
             g["hold_episodes"], 100 * g["recovery_step_fraction"]))


def faulty_table(mc, a, images, shipped):
    """The faulty policies' rows, RTA off and on (run where missing)."""
    lines = ["RTA against faulty policies: %d nominal episodes each, master seed %d (`%s`)" %
             (a.episodes, a.seed, command_line("rta_table.py")), "",
             "| policy | RTA | contacts | joint-limit episodes | min clearance, cm (min / p1 / median) | success "
             "| first entry, mean s | episodes switched | into HOLD | steps on the recovery |",
             "|---|---|---:|---:|---|---:|---:|---:|---:|---:|"]
    for f in a.faulty:
        image, noise = {"random": (os.path.join(images, "random.img"), 0.0),
                        "sign-flip": (os.path.join(images, "sign-flip.img"), 0.0),
                        "noise": (shipped, a.noise),
                        "ignore": (a.ignore_image, 0.0)}[f]
        if image is None:
            print("rta_table: no --ignore-image: the `ignore` rows are left out", file=sys.stderr)
            continue
        name = f if f != "noise" else "%s + output noise %.2g" % (a.shipped, a.noise)
        for rta in ("off", "on"):
            out = os.path.join(a.out, f, "nominal-rta-" + rta)
            wall = run_campaign(mc, a, "nominal", out, policy_options(image, noise, rta))
            lines.append(faulty_row(name, rta, *load(out)))
            print(lines[-1] + (" (%.0f s)" % wall if wall else ""), flush=True)
    return lines


def shipped_table(mc, a, shipped):
    """The shipped policy's switches per campaign, false ones apart (run where missing)."""
    keep_out = table_value("clearance_keep_out_m")
    joint_margin = table_value("rta_joint_margin_deg")
    lines = ["The shipped policy `%s` with the guard, %d episodes per campaign (a switch is false when "
             "the same episode without the guard stayed inside the envelope: no contact, true clearance "
             ">= %.3g m, joint margin >= %.3g deg, not singular)" % (a.shipped, a.episodes, keep_out, joint_margin), "",
             "| campaign | episodes switched | false switches | into HOLD | success off / on | first entry off / on, "
             "mean s | contacts off / on | steps on the recovery |", "|---|---:|---:|---:|---|---|---|---:|"]
    for c in a.campaign:
        outs = {}
        for rta in ("off", "on"):
            outs[rta] = os.path.join(a.out, a.shipped, c + "-rta-" + rta)
            wall = run_campaign(mc, a, c, outs[rta], policy_options(shipped, 0.0, rta))
            if wall:
                print("rta_table: %s %s rta %s: %.0f s" % (a.shipped, c, rta, wall), flush=True)
        (s0, e0), (s1, e1) = load(outs["off"]), load(outs["on"])
        switched = [i for i, r in e1.items() if int(r["rta_to_recovery"]) > 0]
        false = [i for i in switched if not left_envelope(e0[i], keep_out, joint_margin)]
        n = len(e1)
        lines.append("| %s | %d (%.1f %%) | %d (%.1f %%) | %d | %.1f / %.1f %% | %.1f / %.1f | %d / %d | %.2f %% |" %
                     (c, len(switched), 100.0 * len(switched) / n, len(false), 100.0 * len(false) / n,
                      s1["rta"]["hold_episodes"], 100 * s0["success_rate"], 100 * s1["success_rate"], first_entry(e0),
                      first_entry(e1), s0["terminated_collision"], s1["terminated_collision"],
                      100 * s1["rta"]["recovery_step_fraction"]))
        print(lines[-1], flush=True)
    return lines


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True)
    p.add_argument("--episodes", type=int, default=500)
    p.add_argument("--seed", type=int, default=8675309)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--faulty", nargs="*", default=["random", "sign-flip", "noise", "ignore"])
    p.add_argument("--ignore-image", default=None)
    p.add_argument("--noise", type=float, default=0.5)
    p.add_argument("--shipped", default="ppo-s1")
    p.add_argument("--campaign", nargs="*", default=CAMPAIGNS)
    a = p.parse_args()
    mc = mc_binary()
    shipped = os.path.join(ROOT, "policy/images", a.shipped + ".img")
    images = os.path.join(a.out, "images")
    if any(f in a.faulty for f in ("random", "sign-flip")) and not os.path.exists(os.path.join(images, "random.img")):
        subprocess.run([sys.executable, os.path.join(ROOT, "policy/eval/faulty_images.py"), "--out", images,
                        "--image", shipped], check=True)
    text = "\n".join(faulty_table(mc, a, images, shipped) + [""] + shipped_table(mc, a, shipped)) + "\n"
    with open(os.path.join(a.out, "rta_table.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
