"""Shared by the browser tests: prerequisites, one 420 s episode, the page's DOM state.

Every missing prerequisite raises Missing with what to install: a browser test never skips.
"""
import csv
import fcntl
import importlib.util
import tempfile
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VIEW = os.path.join(ROOT, "toolchain", "view", "view.py")
PLOT = os.path.join(ROOT, "policy", "plots", "plot_mc.py")  # toolchain/syncarm plot
THREE = os.path.join(ROOT, "toolchain", "view", "node_modules", "three", "package.json")
WINDOW = (1280, 720)  # the viewport of every load (cdp.py)


class Missing(Exception):
    pass


def check_prerequisites():
    if shutil.which("chromium") is None:
        raise Missing("chromium is not installed: apt-get install chromium (toolchain/bootstrap --browser)")
    if not os.path.exists(THREE):
        raise Missing("three.js is not installed in toolchain/view/node_modules: "
                      "cd toolchain/view && npm ci (toolchain/bootstrap --browser; needs npm)")
    if importlib.util.find_spec("matplotlib") is None:
        raise Missing("python3-matplotlib is not installed (syncarm plot): toolchain/bootstrap")
    if importlib.util.find_spec("PIL") is None:
        raise Missing("python3-pil is not installed: apt-get install python3-pil (toolchain/bootstrap --browser)")


def run(cmd, what, timeout=120):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        sys.stderr.write(p.stdout + p.stderr)
        raise RuntimeError(f"{what} failed with exit code {p.returncode}: {' '.join(cmd)}")
    return p.stdout


def make_episode(mc, work, seed=1):
    """One default-scenario DLS episode of 420 s with its series, replay and figures
    (`syncarm plot`, in RUN/plots), and its page. Returns (RUN, page, figure names)."""
    out = os.path.join(work, "mc")
    shutil.rmtree(out, ignore_errors=True)
    run([mc, "--guidance", "dls", "--episodes", "1", "--series", "1", "--seed", str(seed),
         "--jobs", "1", "--out", out], "syncarm-mc")
    for name in ("replay.csv", "replay.json", "series.csv", "episodes.csv"):
        if not os.path.exists(os.path.join(out, name)):
            raise RuntimeError(f"syncarm-mc wrote no {name} in {out}")
    run(["/usr/bin/python3", PLOT, out], "syncarm plot")
    figures = sorted(os.listdir(os.path.join(out, "plots")))
    html = os.path.join(work, "replay.html")
    run(["/usr/bin/python3", VIEW, out, "--html", html], "view.py --html")
    return out, html, figures


def claim_sil_slot():
    """A SIL slot as tests/support/sil_slot.hpp takes one (an flock on
    TMP/syncarm-sil-slots/domain-D.lock, held while the returned file is open):
    (domain, run id 1000 + domain, lock file)."""
    slots = os.path.join(tempfile.gettempdir(), "syncarm-sil-slots")
    os.makedirs(slots, exist_ok=True)
    for d in range(1, 233):
        f = open(os.path.join(slots, f"domain-{d}.lock"), "a")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return d, 1000 + d, f
        except OSError:
            f.close()
    raise RuntimeError(f"every SIL slot in {slots} is taken")


def make_sil_run(sil, work, steps=100):
    """A short SIL episode (DDS joint path: no CAN ports) on its own slot, and its page."""
    out = os.path.join(work, "sil")
    shutil.rmtree(out, ignore_errors=True)
    domain, run_id, lock = claim_sil_slot()
    with lock:
        run([sil, "--seed", "1", "--campaign", "nominal", "--guidance", "dls", "--steps", str(steps),
             "--joint-bus", "dds", "--domain", str(domain), "--run-id", str(run_id), "--out", out],
            "syncarm-sil", timeout=150)
    for name in ("replay.csv", "replay.json", "telemetry.csv", "telemetry.png"):
        if not os.path.exists(os.path.join(out, name)):
            raise RuntimeError(f"syncarm-sil wrote no {name} in {out}")
    html = os.path.join(work, "replay.html")
    run(["/usr/bin/python3", VIEW, out, "--html", html], "view.py --html")
    return out, html


def last_rows(out):
    def last(name):
        with open(os.path.join(out, name), newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise RuntimeError(f"{out}/{name} has no rows")
        return rows[-1]
    if os.path.exists(os.path.join(out, "telemetry.csv")):  # a SIL folder
        return last("replay.csv"), last("telemetry.csv")
    return last("replay.csv"), last("series.csv"), last("episodes.csv")


def dom_values(dom, ids):
    """The text of the elements with these ids (the page writes its state there)."""
    if 'data-ready="1"' not in dom:
        err = re.search(r'data-error="([^"]*)"', dom)
        status = re.search(r'id="status">([^<]*)<', dom)
        raise RuntimeError("the page did not draw its first frame: "
                           f"{(err.group(1) if err else status.group(1) if status else 'no status')}")
    out = {}
    for i in ids:
        m = re.search(rf'id="{i}"[^>]*>([^<]*)<', dom)
        if not m:
            raise RuntimeError(f"the page has no element #{i}")
        out[i] = m.group(1)
    return out


def file_url(path, query):
    return "file://" + os.path.abspath(path) + query
