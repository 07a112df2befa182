#!/usr/bin/python3
"""Measures the constants of the campaign scaling model (docs/scaling.md):
per-episode cost, throughput for N ranks, rank 0's cost per gathered
episode, the merge cost, and the MPI start-up cost. Prints a markdown table;
asserts nothing (a benchmark, not a test).

    /usr/bin/python3 tests/bench/mc/mc_scaling.py --mc build/default/bin/syncarm-mc \
        [--episodes 16] [--repeat 3] [--out build/default/bench/mc_scaling]

Each configuration runs --repeat times, interleaved (round-robin, so load on
a shared host hits them alike); the tables give medians.
"""

import argparse
import json
import pathlib
import shutil
import statistics
import subprocess
import time

ROOT = pathlib.Path(__file__).resolve().parents[3]
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]


def scenario(work, episode_s):
    src = ROOT / "sim/models/scenario.json"
    cfg = json.loads(src.read_text())
    cfg["flight_config"] = str((src.parent / cfg["flight_config"]).resolve())
    cfg["scenario"]["episode_s"] = episode_s
    p = work / ("scenario_%g.json" % episode_s)
    p.write_text(json.dumps(cfg))
    return p


def timed(cmd, out, fresh=True):
    if fresh:
        shutil.rmtree(out, ignore_errors=True)
    t0 = time.monotonic()
    subprocess.run([str(c) for c in cmd], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    info = json.loads((out / "run.json").read_text()) if (out / "run.json").exists() else {}
    return wall, info


def configurations(a, work):
    """(throughput runs of full episodes, overhead runs of one-step episodes, the tiny options)."""
    full = ["--guidance", "dls", "--campaign", "nominal", "--seed", "1", "--series", "0"]
    e = str(a.episodes)
    configs = {
        "1 process, --jobs 1": [a.mc, *full, "--episodes", e, "--jobs", "1"],
        "1 process, --jobs 2": [a.mc, *full, "--episodes", e, "--jobs", "2"],
        "mpirun -np 1": [*MPIRUN, "-np", "1", a.mc, *full, "--episodes", e, "--jobs", "1"],
        "mpirun -np 2": [*MPIRUN, "-np", "2", a.mc, *full, "--episodes", e, "--jobs", "1"],
        "mpirun -np 4": [*MPIRUN, "-np", "4", a.mc, *full, "--episodes", e, "--jobs", "1"],
    }
    # Overheads: one-step episodes make the per-episode exchange visible.
    tiny = ["--guidance", "dls", "--campaign", "nominal", "--seed", "1", "--series", "0",
            "--config", scenario(work, 0.3)]
    overhead = {
        "np2 tiny x400": [*MPIRUN, "-np", "2", a.mc, *tiny, "--episodes", "400", "--jobs", "1"],
        "np1 tiny x1": [*MPIRUN, "-np", "1", a.mc, *tiny, "--episodes", "1", "--jobs", "1"],
        "np2 tiny x2": [*MPIRUN, "-np", "2", a.mc, *tiny, "--episodes", "2", "--jobs", "1"],
        "np4 tiny x4": [*MPIRUN, "-np", "4", a.mc, *tiny, "--episodes", "4", "--jobs", "1"],
        "proc tiny x1": [a.mc, *tiny, "--episodes", "1", "--jobs", "1"],
    }
    return configs, overhead, tiny


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mc", required=True)
    ap.add_argument("--episodes", type=int, default=16)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default="build/default/bench/mc_scaling")
    a = ap.parse_args()
    work = pathlib.Path(a.out).resolve()
    work.mkdir(parents=True, exist_ok=True)
    configs, overhead, tiny = configurations(a, work)
    res = {k: [] for k in [*configs, *overhead, "merge x400"]}
    for r in range(a.repeat):
        for name, cmd in {**configs, **overhead}.items():
            out = work / name.replace(" ", "_").replace(",", "").replace("-", "")
            res[name].append(timed([*cmd, "--out", out], out))
        # Merge: the 400-episode journal of the tiny np2 run, read and written again.
        src = work / "np2_tiny_x400"
        res["merge x400"].append(timed([a.mc, *tiny, "--episodes", "400", "--merge", "--out", src], src, fresh=False))
        print("round %d/%d done" % (r + 1, a.repeat), flush=True)
    report(a, configs, res)
    (work / "results.json").write_text(json.dumps({k: [[w, i] for w, i in v] for k, v in res.items()}, indent=1))


def report(a, configs, res):
    """Prints the two markdown tables (medians)."""
    e = str(a.episodes)
    med = lambda name, f: statistics.median(f(w, i) for w, i in res[name])
    print("\n| configuration (%s episodes of 420 s) | wall s | episodes/s | ratio to 1 process, --jobs 1 |" % e)
    print("|---|---|---|---|")
    base = med("1 process, --jobs 1", lambda w, i: w)
    for name in configs:
        w = med(name, lambda w, i: w)
        print("| %s | %.2f | %.3f | %.2f |" % (name, w, a.episodes / w, base / w))
    c_ep = med("1 process, --jobs 1", lambda w, i: i["wall_s"] / i["episodes_run"])
    svc = med("np2 tiny x400", lambda w, i: i["lead_service_s"] / max(i["remote_records"], 1))
    rec_bytes = med("np2 tiny x400", lambda w, i: i["remote_bytes"] / max(i["remote_records"], 1))
    merge = med("merge x400", lambda w, i: i["write_s"] / 400)
    merge_wall = med("merge x400", lambda w, i: w)
    start = {n: med(k, lambda w, i: w) for n, k in ((0, "proc tiny x1"), (1, "np1 tiny x1"), (2, "np2 tiny x2"),
                                                     (4, "np4 tiny x4"))}
    print("\n| constant | median | how |")
    print("|---|---|---|")
    print("| c_ep: one 420 s episode on one core | %.3f s | 1 process, --jobs 1, wall / episodes |" % c_ep)
    print("| c_svc: rank 0 per gathered episode | %.1f us | run.json lead_service_s / remote_records, "
          "np 2, 400 one-step episodes |" % (svc * 1e6))
    print("| record size (no series) | %.0f B | remote_bytes / remote_records |" % rec_bytes)
    print("| c_write: final files per episode | %.1f us | --merge of 400 episodes, run.json write_s / 400 |"
          % (merge * 1e6))
    print("| --merge of 400 episodes, whole process | %.3f s | wall |" % merge_wall)
    for n in (0, 1, 2, 4):
        label = "one process, no MPI" if n == 0 else "mpirun -np %d" % n
        print("| start-up + 1 one-step episode per rank, %s | %.3f s | wall |" % (label, start[n]))


if __name__ == "__main__":
    main()
