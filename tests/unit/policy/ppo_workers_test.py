#!/usr/bin/python3
"""ppo.py --workers K: rollouts in K processes over torch.distributed, gloo (issue 17).

  identity  K = 2 twice: bit-identical weights, progress and episodes; a
            K = 2 run stopped at its first checkpoint and resumed ends with
            the same bits. Every env ends its first episode within the
            1,400 steps between restarts (the env's 420 s limit), and
            episodes.csv has them, both workers' included.
  layout    K = 1 gives the single-process trainer's bits and files; in a
            K = 2 rollout, env w's column starts with the first observation
            of worker w's own env seed (a BatchEnv made here): worker 0 the
            single trainer's, worker 1 another; resuming with another K
            exits 2; a killed worker fails the learner with a message
            naming it, without hanging, and no worker outlives it.

    ppo_workers_test.py --build-dir BUILD --case identity|layout

Fails (never skips) where torch.distributed or its gloo backend is missing.
"""
import argparse
import csv
import os
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "policy/train"))
import envs  # noqa: E402  (threads, malloc: before torch)

import numpy as np  # noqa: E402
import torch  # noqa: E402
import torch.distributed as dist  # noqa: E402

PY = sys.executable
PPO = os.path.join(ROOT, "policy/train/ppo.py")
# 2 envs (one per worker) x 200 steps; the envs restart every 7 rollouts = 1,400 steps, one full episode.
ARGS = ["--n-envs", "2", "--rollout", "200", "--norm-warmup", "256", "--checkpoint-every", "7",
        "--total-steps", "3200", "--lr-actor", "1e-4"]
SEED = 3


def cmd(build, out, extra):
    return [PY, PPO, "--out", out, "--build-dir", build, "--seed", str(SEED), "--quiet"] + ARGS + extra


def train(build, out, extra):
    c = cmd(build, out, extra)
    print("+", " ".join(c), flush=True)
    subprocess.run(c, check=True, stdout=subprocess.DEVNULL, timeout=240)
    return torch.load(os.path.join(out, "checkpoint.pt"))


def weights_equal(a, b):
    return all(torch.equal(a[net][k], b[net][k]) for net in ("actor", "critic") for k in a[net])


def rows(run, name):
    lines = open(os.path.join(run, name)).read().splitlines()
    # Same training data; only progress.csv's wall-time columns may differ.
    return [ln.split(",")[:12] for ln in lines] if name == "progress.csv" else lines


def same_files(x, y):
    return all(rows(x, n) == rows(y, n) for n in ("progress.csv", "episodes.csv"))


def case_identity(build, tmp):
    run = lambda name: os.path.join(tmp, name)  # noqa: E731
    a = train(build, run("a"), ["--workers", "2"])
    b = train(build, run("b"), ["--workers", "2"])
    assert a["iteration"] == 8, a["iteration"]
    assert weights_equal(a, b) and same_files(run("a"), run("b")), "K = 2: same seed, different bits"
    f = train(build, run("f"), ["--workers", "2", "--time-limit-s", "1e-6"])
    assert f["iteration"] == 7 and f["pending"] is not None, f["iteration"]
    f = train(build, run("f"), ["--workers", "2", "--resume"])
    assert weights_equal(a, f) and same_files(run("a"), run("f")), "K = 2: resume is not bit-identical"
    # Each env runs its first episode to the 420 s limit (1,400 steps) within the first 7 rollouts.
    with open(os.path.join(run("a"), "episodes.csv")) as fh:
        ends = list(csv.DictReader(fh))
    assert len(ends) >= 2 and all(int(e["length"]) <= 1400 for e in ends), ends
    with open(os.path.join(run("a"), "workers.csv")) as fh:
        per = {}
        for r in csv.DictReader(fh):
            per[r["worker"]] = per.get(r["worker"], 0) + int(r["episodes"])
    assert per.get("0", 0) >= 1 and per.get("1", 0) >= 1 and sum(per.values()) == len(ends), (per, len(ends))


def worker_pids(pid):
    """Children of pid that are dist_worker.py processes: {worker index: pid}."""
    found = {}
    for task in os.listdir("/proc/%d/task" % pid):
        with open("/proc/%d/task/%s/children" % (pid, task)) as fh:
            for child in fh.read().split():
                try:
                    argv = open("/proc/%s/cmdline" % child, "rb").read().split(b"\0")
                except OSError:
                    continue
                if len(argv) > 2 and argv[1].endswith(b"dist_worker.py"):
                    found[int(argv[2])] = int(child)
    return found


def case_layout(build, tmp):
    import dist_rollout

    s = train(build, os.path.join(tmp, "s"), [])
    g = train(build, os.path.join(tmp, "g"), ["--workers", "1"])
    assert weights_equal(s, g) and same_files(os.path.join(tmp, "s"), os.path.join(tmp, "g")), \
        "K = 1 differs from the single-process trainer"
    # Every rollout restarts the envs (--checkpoint-every 1); stopped at iteration 1, pending is rollout 1.
    p = os.path.join(tmp, "p")
    ck = train(build, p, ["--workers", "2", "--checkpoint-every", "1", "--time-limit-s", "1e-6"])
    obs = ck["pending"]["obs"]
    se = envs.import_env(build)
    assert ck["iteration"] == 1 and obs.shape == (201, 2, se.OBS_DIM), obs.shape
    reset_seed = SEED * 1_000_003 + 1
    for w in range(2):
        one = se.BatchEnv(envs.SCENARIO, "nominal", 1, 1, 1)
        first = one.reset(dist_rollout.worker_seed(reset_seed, w))[0]
        assert np.array_equal(obs[0, w], first[0]), "worker %d's envs did not start its rollout" % w
        assert not np.array_equal(obs[-1, w], obs[0, w]) and np.abs(ck["pending"]["act"][:, w]).sum() > 0, w
    single = se.BatchEnv(envs.SCENARIO, "nominal", 2, 1, 1).reset(reset_seed)[0]
    assert np.array_equal(obs[0, 0], single[0]), "worker 0 does not keep the single trainer's env seed"
    assert not np.array_equal(obs[0, 1], single[1]), "worker 1 runs the single trainer's episode 1"

    r = subprocess.run(cmd(build, p, ["--workers", "1", "--resume"]), capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "--workers 2" in r.stderr, (r.returncode, r.stderr)

    # Killed once the learner logged an iteration: it must fail soon, naming worker 1.
    k = os.path.join(tmp, "k")
    proc = subprocess.Popen(cmd(build, k, ["--workers", "2", "--total-steps", "10000000"]),
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        t0 = time.time()
        while not (os.path.exists(os.path.join(k, "progress.csv"))
                   and len(open(os.path.join(k, "progress.csv")).read().splitlines()) > 1):
            assert proc.poll() is None and time.time() - t0 < 120, "the K = 2 run did not start"
            time.sleep(0.1)
        pids = worker_pids(proc.pid)
        assert sorted(pids) == [0, 1], pids
        # Stopped, then killed: by then the learner waits on worker 1's reply, where a dead peer's reset
        # arrives before its exit status and was once reported as a timeout (issue 26).
        os.kill(pids[1], signal.SIGSTOP)
        time.sleep(1.0)
        os.kill(pids[1], signal.SIGKILL)
        err = proc.communicate(timeout=60)[1]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    print(err.strip().splitlines()[-1])
    assert proc.returncode == 1 and "rollout worker 1 (pid %d) exited with code -9" % pids[1] in err, (
        proc.returncode, err)
    time.sleep(0.5)
    assert all(not os.path.exists("/proc/%d" % q) or "Z" in open("/proc/%d/stat" % q).read().split()[2]
               for q in pids.values()), "a worker outlived the learner"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", required=True)
    p.add_argument("--case", required=True, choices=("identity", "layout"))
    a = p.parse_args()
    assert dist.is_available() and dist.is_gloo_available(), "torch.distributed with gloo is needed (python3-torch)"
    with tempfile.TemporaryDirectory() as tmp:
        {"identity": case_identity, "layout": case_layout}[a.case](os.path.abspath(a.build_dir), tmp)
    print("ppo --workers %s: OK" % a.case)


if __name__ == "__main__":
    main()
