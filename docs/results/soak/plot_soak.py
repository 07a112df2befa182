#!/usr/bin/env python3
"""Plots a syncarm-soak CSV (tests/soak/soak_main.cpp): the FSW's RSS, open
fds and threads, and the executive's health, per episode.

    /usr/bin/python3 docs/results/soak/plot_soak.py soak.csv soak.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src: str, dst: str) -> None:
    with open(src, newline="") as f:
        rows = list(csv.DictReader(f))
    ep = [int(r["episode"]) for r in rows]

    def col(name, scale=1.0):
        return [float(r[name]) * scale for r in rows]

    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    ax[0].plot(ep, col("rss_kb", 1 / 1024), ".-", ms=3)
    ax[0].set_ylabel("VmRSS (MiB)")
    ax[0].set_title(f"syncarm-fsw over {len(rows)} back-to-back 420 s episodes, one lifetime")
    ax[1].plot(ep, col("fds"), ".-", ms=3, label="open fds")
    ax[1].plot(ep, col("threads"), ".-", ms=3, label="threads")
    ax[1].set_ylabel("count")
    ax[1].legend()
    for g in ("control", "guidance", "health", "telemetry"):
        ax[2].plot(ep, col(f"exec_max_us_{g}", 1e-3), ".-", ms=3, label=g)
    ax[2].set_ylabel("exec max so far (ms, wall)")
    ax[2].legend(fontsize=8)
    ax[3].plot(ep, col("overruns"), ".-", ms=3, label="budget overruns (largest group, cumulative)")
    ax[3].plot(ep, col("deadline_misses"), ".-", ms=3, label="deadline misses (cumulative)")
    ax[3].plot(ep, col("wall_s"), ".", ms=3, label="episode wall time (s)")
    ax[3].set_xlabel("episode (seed)")
    ax[3].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
