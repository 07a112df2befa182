#!/usr/bin/python3
"""syncarm plot: PNGs equivalent to the paper's Figures 5, 6, 8, 9, 10 and 11
from `syncarm mc` output folders (episodes.csv, series.csv, summary.json).

    syncarm plot DIR [DIR ...] [--out OUTDIR] [--label NAME ...]

The first DIR drives Figures 5, 6, 8 and 11; Figures 9 and 10 overlay every
DIR (the paper compares nominal and spin-error there). Degrees and
centimetres only here, at the edge (SPEC §2). Debian's matplotlib + numpy.
The agent step is summary.json's agent_step_s (the flight table's, written
by syncarm mc); this script runs without the env module.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HIST_BINS = 30  # about this many bins over the range of a histogram


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    # Text columns (the hash, the closest approach's part and body) are kept as text.
    text = {"hash", "min_clearance_part", "min_clearance_body"}
    return {k: np.array([r[k] for r in rows]) if k in text else np.array([float(r[k]) for r in rows])
            for k in rows[0]}


def load(folder):
    ep = read_csv(os.path.join(folder, "episodes.csv"))
    series_path = os.path.join(folder, "series.csv")
    se = read_csv(series_path) if os.path.exists(series_path) else {}
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    if "agent_step_s" not in summary:
        raise ValueError("summary.json has no agent_step_s (a syncarm mc before issue 27: run it again)")
    return ep, se, summary


def fig5(ep, summary, out):
    """Figure 5: grasp location in the target frame, coloured by success."""
    ok = ep["success"] > 0.5
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.scatter(ep["grasp_x_m"][ok], ep["grasp_y_m"][ok], s=10, c="tab:green", label="success")
    ax.scatter(ep["grasp_x_m"][~ok], ep["grasp_y_m"][~ok], s=14, c="tab:red", marker="x", label="failure")
    r = max(0.5, float(np.max(np.hypot(ep["grasp_x_m"], ep["grasp_y_m"]))))
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(r * np.cos(t), r * np.sin(t), "k--", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("grasp point $x_T$ [m]")
    ax.set_ylabel("grasp point $y_T$ [m]")
    ax.set_title(f"Grasp location vs success ({100 * summary['success_rate']:.1f} % of {len(ok)})")
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_grasp_success.png"), dpi=130)
    plt.close(fig)


def fig6(se, summary, out):
    """Figure 6: EE error evolution over the episodes with a time series."""
    if not se:
        return
    th = summary["thresholds"]
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    keys = [("r_ax_m", 100.0, "$\\tilde r_{ax}$ [cm]", 100 * th["position_m"]),
            ("r_tx_m", 100.0, "$\\tilde r_{tx}$ [cm]", 100 * th["position_m"]),
            ("theta_deg", 1.0, "$\\tilde\\theta$ [deg]", th["theta_deg"])]
    episodes = np.unique(se["episode"])
    for ax, (k, scale, label, thr) in zip(axes, keys):
        for e in episodes:
            m = se["episode"] == e
            ax.plot(se["t_s"][m], np.maximum(scale * se[k][m], 1e-9), lw=0.4, alpha=0.35)
        ax.axhline(thr, color="k", ls="--", lw=1.0, label="threshold")
        ax.set_yscale("log")
        ax.set_ylabel(label)
        ax.grid(True, which="major", alpha=0.3)
    axes[0].legend(loc="upper right")
    axes[0].set_title(f"EE error evolution over {len(episodes)} episodes")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_error_evolution.png"), dpi=130)
    plt.close(fig)


def fig8(ep, out):
    """Figure 8: spin (synchronization) error vs grasp angle, coloured by success."""
    ok = ep["success"] > 0.5
    ang = np.degrees(np.arctan2(ep["grasp_y_m"], ep["grasp_x_m"]))
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.scatter(ang[ok], ep["spin_error_deg_s"][ok], s=10, c="tab:green", label="success")
    ax.scatter(ang[~ok], ep["spin_error_deg_s"][~ok], s=14, c="tab:red", marker="x", label="failure")
    ax.set_xlabel("grasp point azimuth in the target frame [deg]")
    ax.set_ylabel("$\\omega_{err}$ [deg/s]")
    ax.set_title("Synchronization error vs success")
    ax.legend(loc="upper right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8_spin_error_success.png"), dpi=130)
    plt.close(fig)


def histogram(runs, key, xlabel, title, name, out, step):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    data = [ep[key][ep[key] >= 0] for _, ep in runs]
    lo = min((float(np.min(d)) for d in data if len(d)), default=0.0)
    hi = max((float(np.max(d)) for d in data if len(d)), default=1.0)
    # Bin edges on the agent-step grid (step s), so no bin catches more sample times than another.
    width = step * max(1, int(np.ceil((hi - lo) / HIST_BINS / step)))
    bins = np.arange(np.floor(lo / step) * step - step / 2, hi + width, width)
    for (label, _), d in zip(runs, data):
        ax.hist(d, bins=bins, alpha=0.55, label=f"{label} (mean {np.mean(d):.1f} s)")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("episodes")
    ax.set_title(title)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=130)
    plt.close(fig)


def fig11(ep, summary, out):
    """Figure 11: success rate vs the thresholds, for several hold times."""
    holds = sorted(int(k.split("hold")[1]) for k in ep if k.startswith("tight_pos_m_hold"))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    pos = np.concatenate([ep[f"tight_pos_m_hold{h}"] for h in holds])
    pos = pos[np.isfinite(pos)]
    lo = max(float(np.min(pos)) / 3 if len(pos) else 1e-9, 1e-12)
    xs = np.logspace(np.log10(lo), np.log10(0.1), 300)
    for h in holds:
        t = ep[f"tight_pos_m_hold{h}"]
        a.plot(100 * xs, [100 * np.mean(t < x) for x in xs], label=f"$t_{{min}}$ = {h} s")
    a.axvline(100 * summary["thresholds"]["position_m"], color="k", ls="--", lw=0.8)
    a.set_xscale("log")
    a.set_xlabel("threshold on $\\tilde r_{ax}, \\tilde r_{tx}$ [cm] ($\\tilde\\theta$ < %g deg)"
                 % summary["thresholds"]["theta_deg"])
    a.set_ylabel("success rate [%]")
    a.legend()
    a.grid(alpha=0.3, which="both")
    ang = np.concatenate([ep[f"tight_theta_deg_hold{h}"] for h in holds])
    ang = ang[np.isfinite(ang)]
    lo = max(float(np.min(ang)) / 3 if len(ang) else 1e-9, 1e-12)
    xs = np.logspace(np.log10(lo), np.log10(20.0), 300)
    for h in holds:
        t = ep[f"tight_theta_deg_hold{h}"]
        b.plot(xs, [100 * np.mean(t < x) for x in xs], label=f"$t_{{min}}$ = {h} s")
    b.axvline(summary["thresholds"]["theta_deg"], color="k", ls="--", lw=0.8)
    b.set_xscale("log")
    b.set_xlabel("threshold on $\\tilde\\theta$ [deg] ($\\tilde r$ < %g cm)"
                 % (100 * summary["thresholds"]["position_m"]))
    b.legend()
    b.grid(alpha=0.3, which="both")
    fig.suptitle("Success sensitivity to the thresholds")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig11_threshold_sensitivity.png"), dpi=130)
    plt.close(fig)


def table(runs):
    """Markdown table of the runs' summaries (for docs/results)."""
    lines = ["| campaign | episodes | success | first entry mean / max [s] | longest inside mean [s] "
             "| tightest 100 % position (hold 30 s) | tightest 100 % theta (hold 30 s) | saturated ticks | hash |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for label, ep, _, s in runs:
        t = s["tightest_thresholds_100pct"]["30s"]
        lines.append(f"| {label} | {s['episodes']} | {100 * s['success_rate']:.1f} % | "
                     f"{s['first_entry_mean_s']:.1f} / {s['first_entry_max_s']:.1f} | "
                     f"{s['longest_inside_mean_s']:.1f} | {t['position_m']:.3g} m | "
                     f"{t['theta_deg']:.3g} deg | {s['saturated_ticks']} | `{s['campaign_hash']}` |")
    return "\n".join(lines)


def main(argv):
    p = argparse.ArgumentParser(prog="syncarm plot", description=__doc__.split("\n")[0])
    p.add_argument("dirs", nargs="+", help="syncarm mc output folders")
    p.add_argument("--out", help="folder for the PNGs (default: FIRST_DIR/plots)")
    p.add_argument("--label", nargs="*", help="legend names (default: the campaign names)")
    p.add_argument("--table", action="store_true", help="also print a Markdown summary table")
    a = p.parse_args(argv)
    runs = []
    for i, d in enumerate(a.dirs):
        try:
            ep, se, summary = load(d)
        except (OSError, KeyError, ValueError) as e:
            print(f"syncarm plot: cannot read {d}: {e}", file=sys.stderr)
            return 1
        label = a.label[i] if a.label and i < len(a.label) else summary.get("campaign", d)
        runs.append((label, ep, se, summary))
    out = a.out or os.path.join(a.dirs[0], "plots")
    os.makedirs(out, exist_ok=True)
    _, ep, se, summary = runs[0]
    fig5(ep, summary, out)
    fig6(se, summary, out)
    fig8(ep, out)
    pairs = [(label, e) for label, e, _, _ in runs]
    steps = {s["agent_step_s"] for _, _, _, s in runs}
    if len(steps) != 1:
        print(f"syncarm plot: the folders' agent steps differ: {sorted(steps)} s", file=sys.stderr)
        return 1
    step = steps.pop()
    histogram(pairs, "first_entry_s", "first entry in the thresholds [s]",
              "First EE entry in threshold", "fig9_first_entry_hist.png", out, step)
    histogram(pairs, "longest_inside_s", "longest consecutive time in the thresholds [s]",
              "EE consecutive time in threshold", "fig10_longest_inside_hist.png", out, step)
    fig11(ep, summary, out)
    print(f"syncarm plot: figures 5, 6, 8, 9, 10, 11 -> {out}")
    if a.table:
        print(table(runs))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
