#!/usr/bin/python3
"""ppo.py --workers K: where an iteration's time goes, for K = 1, 2, 4 and the
single-process trainer side by side (issue 17). Prints figures, asserts nothing.

    /usr/bin/python3 policy/train/bench_workers.py [--build-dir B] [--workers 0,1,2,4]
        [--repeats 3] [--iters 6] [--n-envs 16] [--rollout 280] [--json FILE]

Each call is ppo.py --no-overlap (env, exchange and update in turn, so each
is timed alone; --overlap for the default's wall time) with the shipped settings (train_shipped.sh: 16 envs x 280
steps, actor lr 1e-4, critic lr 3e-4, no entropy bonus) for --iters
iterations; the runs are alternated over K, --repeats times. Per run, the
first rollout and update are left out (start-up), then medians over the
rest: a worker's rollout time (env + policy, wall and its CPU time), the
learner's update, the weights broadcast, the rollout gather (bytes and s,
after the last worker is ready), assembling the batch, and the wall time
per iteration. The figure printed is the median over the repeats.
On this 2-core machine K = 2 and K = 4 share the cores with the learner:
the CPU time is the cost one core pays, the wall time includes the sharing.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SHIPPED = ["--lr-actor", "1e-4", "--lr-critic", "3e-4", "--ent-coef", "0"]


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def diffs(rows, key):
    """Per-iteration increments of a cumulative progress.csv column."""
    v = [float(r[key]) for r in rows]
    return [b - a for a, b in zip(v, v[1:])]


def med(x):
    return statistics.median(x) if x else float("nan")


def fit(x, y):
    """(intercept, slope) of the least-squares line through (x, y)."""
    mx, my = statistics.fmean(x), statistics.fmean(y)
    sxx = sum((u - mx) ** 2 for u in x)
    slope = sum((u - mx) * (v - my) for u, v in zip(x, y)) / sxx if sxx else 0.0
    return my - slope * mx, slope


def one_run(a, k, out):
    cmd = [sys.executable, os.path.join(HERE, "ppo.py"), "--out", out, "--seed", "1", "--quiet",
           "--overlap" if a.overlap else "--no-overlap",
           "--n-envs", str(a.n_envs), "--rollout", str(a.rollout), "--checkpoint-every", "1000",
           "--total-steps", str(a.iters * a.n_envs * a.rollout), "--workers", str(k)] + SHIPPED
    if a.build_dir:
        cmd += ["--build-dir", a.build_dir]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    prog = read(os.path.join(out, "progress.csv"))
    r = {"update_s": med(diffs(prog, "update_s")), "iter_wall_s": med(diffs(prog, "wall_s")),
         "rollout_wall_s": med([e + p for e, p in zip(diffs(prog, "env_s"), diffs(prog, "policy_s"))])}
    if k:
        ex = read(os.path.join(out, "exchange.csv"))[1:]
        wk = [w for w in read(os.path.join(out, "workers.csv")) if int(w["request"]) > 0]
        r.update({key: med([float(e[key]) for e in ex]) for key in ("bcast_s", "gather_s", "assemble_s", "wait_s")})
        r["bcast_bytes_per_worker"] = med([int(e["bcast_bytes"]) for e in ex])
        r["gather_bytes"] = med([int(e["gather_bytes"]) for e in ex])
        r["worker_rollout_wall_s"] = med([float(w["env_s"]) + float(w["policy_s"]) for w in wk])
        r["worker_rollout_cpu_s"] = med([float(w["cpu_s"]) for w in wk])
        r["envs_per_worker"] = med([int(w["envs"]) for w in wk])
    return r


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir")
    p.add_argument("--workers", default="0,1,2,4", help="K values; 0: the single-process trainer")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--iters", type=int, default=6)
    p.add_argument("--n-envs", type=int, default=16)
    p.add_argument("--rollout", type=int, default=280)
    p.add_argument("--overlap", action="store_true", help="ppo.py --overlap (the default of ppo.py): checks the "
                   "overlapped form of the model; the per-part times then share the cores")
    p.add_argument("--json", help="also write the medians here")
    a = p.parse_args()
    ks = [int(k) for k in a.workers.split(",")]
    runs = {k: [] for k in ks}
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(a.repeats):
            for k in ks:
                runs[k].append(one_run(a, k, os.path.join(tmp, "k%d_%d" % (k, rep))))
                print("repeat %d K=%d: %s" % (rep, k, json.dumps(runs[k][-1])), file=sys.stderr, flush=True)
    table = {k: {key: med([r[key] for r in runs[k]]) for key in runs[k][0]} for k in ks}
    print("ppo.py %s, %d envs x %d steps, %d iterations, median of %d repeats (ms per iteration):"
          % ("--overlap" if a.overlap else "--no-overlap", a.n_envs, a.rollout, a.iters, a.repeats))
    print("| K | envs/worker | worker rollout wall | worker rollout CPU | update | broadcast | gather | assemble "
          "| iteration wall | broadcast B/worker | gather B |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for k in ks:
        t = table[k]
        ms = lambda key: "%.1f" % (1e3 * t[key]) if key in t else "-"  # noqa: E731
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            k if k else "single", t.get("envs_per_worker", a.n_envs), ms("worker_rollout_wall_s" if k else "rollout_wall_s"),
            ms("worker_rollout_cpu_s"), ms("update_s"), ms("bcast_s"), ms("gather_s"), ms("assemble_s"),
            ms("iter_wall_s"), "%.0f" % t["bcast_bytes_per_worker"] if k else "-",
            "%.0f" % t["gather_bytes"] if k else "-"))
    dist_ks = [k for k in ks if k]
    if len(dist_ks) >= 2:
        # The constants of the scaling model (docs/scaling.md): least squares over the K measured.
        m = [a.n_envs / k for k in dist_ks]
        step = [table[k]["worker_rollout_cpu_s"] / a.rollout for k in dist_ks]
        b, c = fit(m, step)
        print("rollout CPU per agent step with m envs: %.3f ms + %.3f ms x m" % (1e3 * b, 1e3 * c))
        b, c = fit(dist_ks, [table[k]["bcast_s"] for k in dist_ks])
        print("broadcast: %.2f ms + %.2f ms x K" % (1e3 * b, 1e3 * c))
        b, c = fit(dist_ks, [table[k]["gather_s"] + table[k]["assemble_s"] for k in dist_ks])
        print("gather + assemble: %.2f ms + %.2f ms x K" % (1e3 * b, 1e3 * c))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"args": vars(a), "medians": table, "runs": runs}, f, indent=2)


if __name__ == "__main__":
    main()
