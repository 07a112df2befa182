#!/usr/bin/python3
"""Plots a SIL telemetry CSV (syncarm sil): EE errors, mode, saturation."""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
t = [float(r["t_s"]) for r in rows]
fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
ax[0].semilogy(t, [max(float(r["r_ax_m"]), 1e-6) * 100 for r in rows], label="r~_ax (cm)")
ax[0].semilogy(t, [max(float(r["r_tx_m"]), 1e-6) * 100 for r in rows], label="r~_tx (cm)")
ax[0].axhline(5, color="k", lw=0.5)
ax[0].legend()
ax[1].semilogy(t, [max(float(r["theta_deg"]), 1e-6) for r in rows], label="theta~ (deg)")
ax[1].axhline(5, color="k", lw=0.5)
ax[1].legend()
ax[2].plot(t, [int(r["mode"]) for r in rows], label="mode (0 STANDBY, 1 SYNC, 2 HOLD)")
ax[2].plot(t, [int(r["sat_joint_torque"]) for r in rows], label="joint-torque sat. ticks")
ax[2].legend()
ax[2].set_xlabel("mission time (s)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
