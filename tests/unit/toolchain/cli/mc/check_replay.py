#!/usr/bin/python3
"""`syncarm mc`'s replay data (docs/icd/replay.md) against independent facts.

    check_replay.py --mc SYNCARM_MC --work DIR

Runs 2 episodes of 30 s (both kept: --series 2) and checks replay.csv and
replay.json against:
  (a) series.csv and episodes.csv: the last row of each episode has the same
      r_ax/r_tx/theta text as series.csv's last row, the t_s column is exactly
      0.0, 0.1, ... (3 rows per 0.3 s agent step, t = 0 included), and the
      final saturation counters and replay.json's seed, success and first
      entry equal episodes.csv's;
  (b) every quaternion has unit norm;
  (c) the EE pose equals forward kinematics of (r0, q_IB, qm) by the NumPy
      model of tests/unit/toolchain/cli/model/check_model_eval.py (built from
      the URDF, not from fsw/model); the errors equal those recomputed from
      the goal, the EE pose and q_IB (SPEC §6); the goal rotated into T is
      the grasp point of replay.json less the scenario's stand-off along z_T;
  (d) the clearance column is the collision truth every 10th tick: never
      below episodes.csv's min_clearance_m (the minimum over every tick), the
      same text as it where that minimum fell on a row's tick, and a place
      (part, body) on every row.
The file holds 9 significant digits (%.9g), so each comparison allows what
that rounding can move it, derived per row below: a unit norm to 5e-9, not
1e-12 (the rows in memory are checked to 1e-12 by test_mc_journal). Fails,
never skips, when something is missing.
"""

import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[5]
sys.path.insert(0, str(ROOT / "tests/unit/toolchain/cli/model"))
import check_model_eval as fk  # noqa: E402  (the independent NumPy model)

REL = 5e-9  # half a unit in the 9th significant digit, relative


def fail(msg):
    print("check_replay: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def quat_matrix(w, x, y, z):
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def rotation_angle(R):
    return math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))


def short_scenario(work, episode_s):
    src = ROOT / "sim/models/scenario.json"
    cfg = json.loads(src.read_text())
    cfg["flight_config"] = str((src.parent / cfg["flight_config"]).resolve())
    cfg["scenario"]["episode_s"] = episode_s
    out = work / "scenario.json"
    out.write_text(json.dumps(cfg, indent=1))
    return out, cfg


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def vec(row, *names):
    return np.array([float(row[n]) for n in names])


def check_clearance(k, rows, episode):
    """(d): the rows' clearance against episodes.csv's minimum over every tick."""
    ep_min = float(episode["min_clearance_m"])
    if min(float(r["clearance_m"]) for r in rows) < ep_min:
        fail("episode %d: a replay clearance is below episodes.csv's minimum %s" % (k, episode["min_clearance_m"]))
    at_min = [r for r in rows if r["t_s"] == "%.1f" % float(episode["min_clearance_t_s"])]
    on_grid = abs(float(episode["min_clearance_t_s"]) * 10 - round(float(episode["min_clearance_t_s"]) * 10)) < 1e-6
    if on_grid and (not at_min or at_min[0]["clearance_m"] != episode["min_clearance_m"]
                    or at_min[0]["clearance_part"] != episode["min_clearance_part"]
                    or at_min[0]["clearance_body"] != episode["min_clearance_body"]):
        fail("episode %d: the row at t %s is not episodes.csv's minimum %s (%s vs %s)" %
             (k, episode["min_clearance_t_s"], episode["min_clearance_m"], episode["min_clearance_part"],
              episode["min_clearance_body"]))
    if any(not r["clearance_part"] or not r["clearance_body"] for r in rows):
        fail("episode %d: a replay row has no clearance place" % k)


def check_episode(k, rows, series_last, episode, info, model, reach, standoff):
    steps = int(episode["steps"])
    want_t = ["%d.%d" % (i // 10, i % 10) for i in range(3 * steps + 1)]
    if [r["t_s"] for r in rows] != want_t:
        fail("episode %d: t_s is not 0.0, 0.1, ... %s" % (k, want_t[-1]))
    last = rows[-1]
    for col, scol in (("r_ax_m", "r_ax_m"), ("r_tx_m", "r_tx_m"), ("theta_deg", "theta_deg")):
        if last[col] != series_last[scol]:
            fail("episode %d: last %s %s != series.csv %s" % (k, col, last[col], series_last[scol]))
    for col in ("sat_base_torque_ticks", "sat_base_force_ticks", "sat_joint_torque_ticks"):
        if last[col] != episode[col]:
            fail("episode %d: final %s %s != episodes.csv %s" % (k, col, last[col], episode[col]))
    if (str(info["seed"]) != episode["seed"] or int(info["success"]) != int(episode["success"])
            or "%.9g" % info["first_entry_s"] != episode["first_entry_s"]):
        fail("episode %d: replay.json %s disagrees with episodes.csv" % (k, info))
    check_clearance(k, rows, episode)
    grasp_goal = np.array(info["grasp_point_T_m"]) - np.array([0.0, 0.0, standoff])
    worst = dict(norm=0.0, ee=0.0, att=0.0, err=0.0, goal=0.0)
    for r in rows:
        quats = {q: vec(r, *("q_%s_%s" % (q, c) for c in "wxyz")) for q in ("IB", "IT", "IG", "IEE")}
        for q, v in quats.items():
            e = abs(np.linalg.norm(v) - 1.0)
            worst["norm"] = max(worst["norm"], e)
            if e > 4 * REL:
                fail("episode %d t %s: |q_%s| - 1 = %.3g" % (k, r["t_s"], q, e))
        r0 = vec(r, "r0_x_m", "r0_y_m", "r0_z_m")
        qm = vec(r, *("qm%d_rad" % j for j in range(1, 8)))
        ee = vec(r, "ee_x_m", "ee_y_m", "ee_z_m")
        goal = vec(r, "goal_x_m", "goal_y_m", "goal_z_m")
        RB, RT, RG, RE = (quat_matrix(*quats[q]) for q in ("IB", "IT", "IG", "IEE"))
        _, _, _, (R_fk, p_fk) = fk.kinematics(model, r0, RB, qm)
        # What the rounding of the printed inputs and outputs can move each value.
        d_angle = 2 * 4 * REL + REL * np.abs(qm).sum()  # rad: q_IB's and the joints' digits
        tol_p = REL * (np.abs(ee).sum() + np.abs(r0).sum()) + reach * d_angle + 1e-12
        e_p = np.linalg.norm(ee - p_fk)
        e_att = rotation_angle(R_fk.T @ RE)
        worst["ee"], worst["att"] = max(worst["ee"], e_p), max(worst["att"], e_att)
        if e_p > tol_p or e_att > d_angle + 2 * 4 * REL + 1e-12:
            fail("episode %d t %s: EE %s vs FK %s (%.3g m, %.3g rad)" % (k, r["t_s"], ee, p_fk, e_p, e_att))
        rt = RB.T @ (goal - ee)  # SPEC §6: r~ in B, theta~ of R_EE^T R*
        tol_r = REL * (np.abs(goal).sum() + np.abs(ee).sum()) + 8 * REL * np.linalg.norm(goal - ee)
        e_r = max(abs(abs(rt[0]) - float(r["r_ax_m"])), abs(np.linalg.norm(rt[1:]) - float(r["r_tx_m"])))
        e_th = abs(math.degrees(rotation_angle(RE.T @ RG)) - float(r["theta_deg"]))
        worst["err"] = max(worst["err"], e_r)
        if e_r > tol_r + REL * 2 or e_th > math.degrees(16 * REL) + REL * float(r["theta_deg"]) + 1e-9:
            fail("episode %d t %s: errors %s/%s/%s vs recomputed %s, %.9g deg" %
                 (k, r["t_s"], r["r_ax_m"], r["r_tx_m"], r["theta_deg"], rt, e_th))
        e_g = np.linalg.norm(RT.T @ goal - grasp_goal)
        worst["goal"] = max(worst["goal"], e_g)
        if e_g > REL * np.abs(goal).sum() + 8 * REL * np.linalg.norm(goal) + 1e-12:
            fail("episode %d t %s: goal in T %s != grasp - standoff %s" % (k, r["t_s"], RT.T @ goal, grasp_goal))
    print("  episode %d: %d rows, worst |q|-1 %.2g, EE vs FK %.2g m / %.2g rad, errors %.2g m, "
          "goal in T %.2g m" % (k, len(rows), worst["norm"], worst["ee"], worst["att"], worst["err"],
                                 worst["goal"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mc", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    scenario, cfg = short_scenario(work, 30.0)
    out = work / "mc"
    cmd = [a.mc, "--guidance", "dls", "--episodes", "3", "--series", "2", "--seed", "7",
           "--jobs", "1", "--config", str(scenario), "--out", str(out)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr[-2000:]))
    info = json.loads((out / "replay.json").read_text())
    if info["rate_hz"] != 10 or pathlib.Path(info["scenario"]) != scenario.resolve():
        fail("replay.json: rate %s, scenario %s" % (info["rate_hz"], info["scenario"]))
    if [e["episode"] for e in info["episodes"]] != [0, 1]:
        fail("replay.json: episodes %s, want 0 and 1 (--series 2)" % info["episodes"])
    t, body = info["target"], cfg["target"]["body"]
    if (t["radius_m"], t["height_m"]) != (body["radius_m"], body["height_m"]) or \
            [{k: p[k] for k in ("mass_kg", "x_extent_m", "y_from_m", "y_to_m")} for p in
             cfg["target"]["panels"]] != t["panels"]:
        fail("replay.json: target %s differs from the scenario file" % t)
    model = fk.load(info["urdf"])
    # Any joint's lever to the EE is at most the chain's length from the base CoM.
    reach = sum(np.linalg.norm(j["p"]) for j in model[2])
    replay = rows_of(out / "replay.csv")
    series = rows_of(out / "series.csv")
    episodes = rows_of(out / "episodes.csv")
    if sorted({r["episode"] for r in replay}) != ["0", "1"]:
        fail("replay.csv holds episodes %s, want 0 and 1" % sorted({r["episode"] for r in replay}))
    for k in (0, 1):
        mine = [r for r in replay if r["episode"] == str(k)]
        series_last = [r for r in series if r["episode"] == str(k)][-1]
        check_episode(k, mine, series_last, episodes[k], info["episodes"][k], model, reach,
                      cfg["scenario"]["standoff_m"])
    print("check_replay: ok")


if __name__ == "__main__":
    main()
