#!/usr/bin/python3
"""Training throughput, before and after, measured side by side (issue 14).
It prints figures and asserts nothing about time.

    /usr/bin/python3 policy/train/bench_train.py [--build-dir B] [--repeats 3] [--iters 8]

1. ppo.py's own update (Trainer.update: values and GAE, then 4 epochs of
   minibatch 128 over one 16 x 280 rollout of random data) under Debian's
   reference BLAS (LD_LIBRARY_PATH to its libblas.so.3) and under the
   libblas.so.3 alternative (OpenBLAS), each in a fresh interpreter: ms per
   minibatch step, the median of 3 updates after a warm-up one.
2. ppo.py end to end, --no-overlap (env and update in turn, as before)
   against --overlap (rollouts in the worker process during the update):
   env steps / wall s of the whole call, repeats alternated, median.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE_BLAS = "/usr/lib/x86_64-linux-gnu/blas"

UPDATE = r"""
import sys, statistics, tempfile, time
sys.path.insert(0, %r)
import envs, numpy as np, ppo, ppo_args
args = ppo_args.parse(["--out", tempfile.mkdtemp()])
trainer = ppo.Trainer(args)
T, n = args.rollout, args.n_envs
g = np.random.default_rng(0)
O, A = trainer.actor.obs_dim, trainer.actor.act_dim
batch = {"obs": g.standard_normal((T + 1, n, O)).astype(np.float32),
         "act": g.standard_normal((T, n, A)).astype(np.float32),
         "logp": g.standard_normal((T, n)).astype(np.float32),
         "rew": g.standard_normal((T, n)).astype(np.float32),
         "term": np.zeros((T, n), bool), "trunc": np.zeros((T, n), bool),
         "final_obs": np.zeros((T, n, O), np.float32)}
times = []
for i in range(4):
    t = time.perf_counter()
    trainer.update(batch, critic_only=False)
    if i: times.append(time.perf_counter() - t)
minibatches = args.epochs * (T * n // args.minibatch)
blas = sorted({l.split()[-1] for l in open("/proc/self/maps") if "blas" in l.split()[-1]})
print(statistics.median(times) / minibatches * 1e3, blas[0] if blas else "?")
"""


def update_ms(reference):
    env = dict(os.environ)
    if reference:
        env["LD_LIBRARY_PATH"] = REFERENCE_BLAS
    out = subprocess.run([sys.executable, "-c", UPDATE % HERE], env=env, capture_output=True, text=True,
                         check=True).stdout.split()
    return float(out[0]), out[1]


def train_rate(build, overlap, iters, tmp):
    out = os.path.join(tmp, "run")
    cmd = [sys.executable, os.path.join(HERE, "ppo.py"), "--out", out, "--seed", "1", "--quiet",
           "--total-steps", str(iters * 4480), "--lr-actor", "1e-4", "--overlap" if overlap else "--no-overlap"]
    if build:
        cmd += ["--build-dir", build]
    t = time.time()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.time() - t
    s = json.load(open(os.path.join(out, "summary.json")))
    return s["ppo_steps"] / wall, s


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--iters", type=int, default=8, help="PPO iterations of 4,480 env steps per call")
    p.add_argument("--update-only", action="store_true", help="part 1 only")
    a = p.parse_args()
    ref, fast, seq, par = [], [], [], []
    for _ in range(a.repeats):
        ref.append(update_ms(True))
        fast.append(update_ms(False))
    print("PPO update (Trainer.update), ms per minibatch of 128, median of %d process(es):" % a.repeats)
    print("  reference BLAS (%s): %.2f ms" % (ref[0][1], statistics.median(r[0] for r in ref)))
    print("  libblas.so.3 alternative (%s): %.2f ms" % (fast[0][1], statistics.median(r[0] for r in fast)))
    print("  ratio %.1fx" % (statistics.median(r[0] for r in ref) / statistics.median(r[0] for r in fast)))
    if a.update_only:
        return
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(a.repeats):
            seq.append(train_rate(a.build_dir, False, a.iters, tmp))
            par.append(train_rate(a.build_dir, True, a.iters, tmp))
    for name, runs in (("--no-overlap (env, then update)", seq), ("--overlap (rollout worker)", par)):
        rates = [r for r, _ in runs]
        t = runs[len(runs) // 2][1]["timers_s"]
        print("ppo.py %s: %.0f env steps/s overall (median of %s); env %.1f s, inference %.1f s, update %.1f s, "
              "wait %.1f s, wall %.1f s" % (name, statistics.median(rates), ", ".join("%.0f" % r for r in rates),
                                           t["env"], t["policy"], t["update"], t["wait"],
                                           runs[len(runs) // 2][1]["wall_s"]))
    print("  ratio %.2fx" % (statistics.median(r for r, _ in par) / statistics.median(r for r, _ in seq)))


if __name__ == "__main__":
    main()
