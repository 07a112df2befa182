"""The files a training run writes into its folder besides the checkpoint:
config.json (or config_resume.json), episodes.csv and progress.csv, and the
progress line on stderr. The model card and plot_curve.py read these files
by their column names, so the headers are defined here once.
"""

import csv
import json
import os
import sys

import numpy as np
import torch

EPISODE_COLUMNS = ["phase", "episode", "env_steps", "scenario_index", "return", "length",
                   "success", "first_entry_s", "longest_inside_s", "collision", "min_clearance_m"]
PROGRESS_COLUMNS = ["iteration", "ppo_steps", "total_env_steps", "episodes", "mean_return_64",
                    "success_rate_64", "pg_loss", "vf_loss", "entropy", "approx_kl", "clipfrac",
                    "std_mean", "wall_s", "env_s", "policy_s", "update_s", "bc_s", "wait_s"]


def write_config(args, resumed):
    """The call's full argument set and library versions, in args.out."""
    # The first call's arguments stay in config.json; a resuming call writes its own beside it.
    with open(os.path.join(args.out, "config_resume.json" if resumed else "config.json"), "w") as f:
        json.dump({"args": vars(args), "torch": torch.__version__, "numpy": np.__version__}, f, indent=2)


def open_logs(out, mode):
    """episodes.csv and progress.csv in out as (file, writer) pairs; a fresh run ("w") writes their headers."""
    epf = open(os.path.join(out, "episodes.csv"), mode, newline="")
    epw = csv.writer(epf)
    prf = open(os.path.join(out, "progress.csv"), mode, newline="")
    prw = csv.writer(prf)
    if mode == "w":
        epw.writerow(EPISODE_COLUMNS)
        prw.writerow(PROGRESS_COLUMNS)
    return (epf, epw), (prf, prw)


def progress(quiet, text):
    """Redraws the one progress line on stderr (nothing with --quiet)."""
    if not quiet:
        sys.stderr.write("\r" + text[:150].ljust(150))
        sys.stderr.flush()
