"""Reads one episode of a run folder (`syncarm mc` or `syncarm sil`/`mission` output) for
the replay page: replay.csv + replay.json (docs/icd, format in toolchain/view/README.md),
telemetry.csv (SIL: the mode at 1 Hz), episodes.csv / summary.json (mc) and the run's
figures (*.png in RUN and RUN/plots). Raises RunError with a message naming the file.
"""
import csv
import glob
import json
import os
import re

# Replay columns the page uses: it gets them as CSV text, the file's own strings.
KINEMATIC = (["t_s", "r0_x_m", "r0_y_m", "r0_z_m", "q_IB_w", "q_IB_x", "q_IB_y", "q_IB_z"]
             + [f"qm{i}_rad" for i in range(1, 8)]
             + ["q_IT_w", "q_IT_x", "q_IT_y", "q_IT_z", "goal_x_m", "goal_y_m", "goal_z_m",
                "q_IG_w", "q_IG_x", "q_IG_y", "q_IG_z", "ee_x_m", "ee_y_m", "ee_z_m",
                "q_IEE_w", "q_IEE_x", "q_IEE_y", "q_IEE_z", "r_ax_m", "r_tx_m", "theta_deg",
                "sat_base_torque_ticks", "sat_base_force_ticks", "sat_joint_torque_ticks"])
# The collision truth's columns (issue 28), where the run has them (older runs do not).
CLEARANCE = ["clearance_m"]
MODE_NAMES = {0: "STANDBY", 1: "SYNC", 2: "HOLD"}  # fsw/exec/status.hpp Mode
# replay.csv column -> telemetry.csv column of the same counter.
SATURATION = {"sat_base_torque_ticks": "sat_base_torque", "sat_base_force_ticks": "sat_base_force",
              "sat_joint_torque_ticks": "sat_joint_torque"}
FIGURE_GLOBS = ["*.png", "plots/*.png"]  # telemetry.png (sil), fig*.png (syncarm plot)
# The figures of the episode itself go first: the SIL's telemetry, the paper's Fig. 6.
FIRST = ["telemetry.png", os.path.join("plots", "fig6_error_evolution.png")]


class RunError(Exception):
    pass


def _read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise RunError(f"cannot read {path}: {e}") from e


def _episode_rows(run, episode):
    path = os.path.join(run, "replay.csv")
    if not os.path.exists(path):
        raise RunError(f"{run} has no replay.csv (a `syncarm mc --series K` or `syncarm sil` output folder)")
    rows = _read_csv(path)
    if not rows:
        raise RunError(f"{path} has no rows")
    missing = [c for c in KINEMATIC + ["episode"] if c not in rows[0]]
    if missing:
        raise RunError(f"{path} lacks the columns {', '.join(missing)}")
    episodes = sorted({int(r["episode"]) for r in rows})
    k = episodes[0] if episode is None else episode
    if k not in episodes:
        raise RunError(f"{path} has no episode {k} (it has {', '.join(map(str, episodes))})")
    return k, [r for r in rows if int(r["episode"]) == k], path


def _csv_text(rows, path):
    """The KINEMATIC (and, where present, CLEARANCE) columns of these rows as CSV text
    (header first), every number checked."""
    cols = KINEMATIC + [c for c in CLEARANCE if c in rows[0]]
    lines = [",".join(cols)]
    for n, r in enumerate(rows):
        values = [r[c] for c in cols]
        try:
            [float(v) for v in values]
        except ValueError as e:
            raise RunError(f"{path}: episode row {n + 1}: {e}") from e
        lines.append(",".join(values))
    return "\n".join(lines) + "\n"


def _telemetry(run, rows):
    """Per replay row, the SIL telemetry's latest row (1 Hz) at or before its t; None
    without telemetry.csv (`syncarm mc`). A SIL folder holds one episode, so every
    telemetry row is taken (its episode count differs from replay.csv's, docs/icd/replay.md)."""
    path = os.path.join(run, "telemetry.csv")
    if not os.path.exists(path):
        return None
    tm = sorted(_read_csv(path), key=lambda r: float(r["t_s"]))
    out, i, last = [], 0, None
    for r in rows:
        t = float(r["t_s"])
        while i < len(tm) and float(tm[i]["t_s"]) <= t + 1e-9:
            last = tm[i]
            i += 1
        out.append(last)
    return out


def _modes_and_saturation(run, rows):
    """The mode per row ("RUN" for syncarm mc), and the saturation columns filled in
    where replay.csv leaves them empty (the SIL's: the FSW counts them, its telemetry
    says them; "nan" when nothing does). Returns (modes, where the mode comes from)."""
    tm = _telemetry(run, rows)
    for n, r in enumerate(rows):
        for col, key in SATURATION.items():
            if r[col] == "":
                r[col] = tm[n][key] if tm and tm[n] else "nan"
    if tm is None:
        return ["RUN"] * len(rows), "RUN (syncarm mc: no mode)"
    modes = [MODE_NAMES.get(int(t["mode"]), t["mode"]) if t else "—" for t in tm]
    return modes, "telemetry.csv (1 Hz; saturation too where replay.csv has none)"


def _episode_meta(run, replay, episode):
    meta = next((e for e in replay.get("episodes", []) if e.get("episode") == episode), {})
    path = os.path.join(run, "episodes.csv")
    if os.path.exists(path):
        row = next((r for r in _read_csv(path) if r["episode"] == str(episode)), None)
        if row:
            meta.setdefault("first_entry_s", float(row["first_entry_s"]))
            meta.setdefault("success", row["success"] == "1")
    if "seed" in meta:
        meta["seed"] = str(meta["seed"])  # 64-bit: a JS number would round it
    return meta


def _natural(name):
    # fig5 before fig10: digit runs compare as numbers.
    return [int(x) if x.isdigit() else x for x in re.split(r"(\d+)", name)]


def figures(run):
    """The run's PNGs, as (name relative to RUN, absolute path): FIRST, then RUN's own,
    then plots/, each in natural order (fig5, fig6, ..., fig11)."""
    out = []
    for pattern in FIGURE_GLOBS:
        for p in sorted(glob.glob(os.path.join(run, pattern)), key=lambda p: _natural(os.path.basename(p))):
            out.append((os.path.relpath(p, run), p))
    rank = {name: i for i, name in enumerate(FIRST)}
    return sorted(out, key=lambda f: rank.get(f[0], len(FIRST)))  # stable: the rest keep their order


def read_run(run, episode=None):
    """Everything the page needs of one episode (page/replay.js reads the fields; "csv" is
    the episode's rows of replay.csv, the columns the page uses)."""
    if not os.path.isdir(run):
        raise RunError(f"{run} is not a folder")
    jpath = os.path.join(run, "replay.json")
    try:
        with open(jpath) as f:
            replay = json.load(f)
    except (OSError, ValueError) as e:
        raise RunError(f"cannot read {jpath}: {e}") from e
    for key in ("urdf", "target", "rate_hz"):
        if key not in replay:
            raise RunError(f"{jpath} has no '{key}'")
    k, rows, path = _episode_rows(run, episode)
    modes, mode_source = _modes_and_saturation(run, rows)
    summary = {}
    spath = os.path.join(run, "summary.json")
    if os.path.exists(spath):
        with open(spath) as f:
            summary = json.load(f)
    return {
        "run": os.path.abspath(run),
        "kind": "sil" if os.path.exists(os.path.join(run, "telemetry.csv")) else "mc",
        "episode": k,
        "episode_meta": _episode_meta(run, replay, k),
        "rate_hz": replay["rate_hz"],
        "urdf": replay["urdf"],
        "scenario": replay.get("scenario", ""),
        "target": replay["target"],
        "thresholds": summary.get("thresholds"),
        "rows": len(rows),
        "csv": _csv_text(rows, path),
        "mode": modes,
        "mode_source": mode_source,
        # Per row, where the clearance was: [part, body] (empty lists: no collision truth).
        "clearance_place": [[r.get("clearance_part", ""), r.get("clearance_body", "")] for r in rows]
        if "clearance_part" in rows[0] else [],
    }
