#!/usr/bin/python3
"""Pure PPO from scratch (issue 14), label `unit`:

  learns       a 98,304-step run (no expert, no warm start) against the
               untrained actor of the same seed: over the first 100 agent
               steps (30 s) of 16 unseen episodes, the trained mean policy's
               return is far above the random policy's (the untrained actor,
               sampled and mean), both measured here.
  determinism  the same seed gives bit-identical weights, with and without
               --overlap; a run stopped at a checkpoint and resumed ends with
               the same bits as one that never stopped.

    ppo_test.py --build-dir BUILD --case learns|determinism
"""
import argparse
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "policy/train"))
import envs  # noqa: E402  (threads, malloc: before torch)

import numpy as np  # noqa: E402
import torch  # noqa: E402

from nets import Actor, ObsNorm  # noqa: E402

torch.set_num_threads(1)
PY = sys.executable
PPO = os.path.join(ROOT, "policy/train/ppo.py")


def train(build, out, seed, extra):
    cmd = [PY, PPO, "--out", out, "--build-dir", build, "--seed", str(seed), "--quiet"] + extra
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return torch.load(os.path.join(out, "checkpoint.pt"))


def weights_equal(a, b):
    return all(torch.equal(a[net][k], b[net][k]) for net in ("actor", "critic") for k in a[net])


def partial_return(se, actor, norm, sample, steps=100, n=16, seed=424242):
    """Mean and standard error of the return of the first `steps` agent steps of n episodes."""
    env = se.BatchEnv(envs.SCENARIO, "nominal", n, 1, 1)
    obs = env.reset(seed)[0].copy()
    total = np.zeros(n)
    gen = torch.Generator().manual_seed(seed)
    for _ in range(steps):
        with torch.no_grad():
            mean, std = actor(norm(torch.from_numpy(obs)))
            act = mean + std * torch.randn(mean.shape, generator=gen) if sample else mean
        obs, rew, _, _, _ = env.step(np.ascontiguousarray(act.numpy(), dtype=np.float32))
        obs = obs.copy()
        total += rew
    return total.mean(), total.std() / np.sqrt(n)


def case_learns(build, tmp):
    seed = 5
    ck = train(build, os.path.join(tmp, "learn"), seed,
               ["--n-envs", "16", "--rollout", "128", "--total-steps", "98304", "--norm-warmup", "2048",
                "--lr-actor", "1e-4", "--lr-critic", "3e-4", "--checkpoint-every", "100"])
    se = envs.import_env(build)
    norm = ObsNorm(se.OBS_DIM)
    norm.load_state_dict(ck["norm"])
    torch.manual_seed(seed)  # the trainer's first draw: its untrained actor
    untrained = Actor(se.OBS_DIM, se.ACT_DIM, ck["args"]["init_std"])
    trained = Actor(se.OBS_DIM, se.ACT_DIM)
    trained.load_state_dict(ck["actor"])
    rand_s, se_s = partial_return(se, untrained, norm, sample=True)
    rand_m, se_m = partial_return(se, untrained, norm, sample=False)
    got, se_t = partial_return(se, trained, norm, sample=False)
    print("return of the first 30 s, 16 episodes: random (sampled) %.3f +- %.3f, random (mean) %.3f +- %.3f, "
          "trained %.3f +- %.3f" % (rand_s, se_s, rand_m, se_m, got, se_t))
    best_random = max(rand_s, rand_m)
    margin = 4.0 * np.hypot(max(se_s, se_m), se_t)
    assert got > best_random + max(1.0, margin), "PPO did not learn: %.3f vs random %.3f" % (got, best_random)


def case_determinism(build, tmp):
    args = ["--n-envs", "4", "--rollout", "64", "--norm-warmup", "256", "--checkpoint-every", "2",
            "--total-steps", "2048", "--lr-actor", "1e-4"]
    a = train(build, os.path.join(tmp, "a"), 3, args)
    b = train(build, os.path.join(tmp, "b"), 3, args)
    assert weights_equal(a, b), "same seed, different weights"
    c = train(build, os.path.join(tmp, "c"), 4, args)
    assert not weights_equal(a, c), "the seed does not matter"
    d = train(build, os.path.join(tmp, "d"), 3, args + ["--no-overlap"])
    e = train(build, os.path.join(tmp, "e"), 3, args + ["--no-overlap"])
    assert weights_equal(d, e), "same seed, different weights (--no-overlap)"
    assert not weights_equal(a, d), "--overlap changed nothing"
    # Stopped by the time limit at its first checkpoint (iteration 2), then resumed.
    f = train(build, os.path.join(tmp, "f"), 3, args + ["--time-limit-s", "1e-6"])
    assert f["iteration"] == 2 and f["pending"] is not None, f["iteration"]
    f = train(build, os.path.join(tmp, "f"), 3, args + ["--resume"])
    assert f["iteration"] == a["iteration"] == 8, (f["iteration"], a["iteration"])
    assert weights_equal(a, f), "resume is not bit-identical"
    for name in ("progress.csv", "episodes.csv"):
        rows = [open(os.path.join(tmp, r, name)).read().splitlines() for r in ("a", "f")]
        # Same training data; only the wall-time columns may differ.
        strip = (lambda lines: [ln.split(",")[:12] for ln in lines]) if name == "progress.csv" else (lambda x: x)
        assert strip(rows[0]) == strip(rows[1]), name


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", required=True)
    p.add_argument("--case", required=True, choices=("learns", "determinism"))
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        {"learns": case_learns, "determinism": case_determinism}[a.case](os.path.abspath(a.build_dir), tmp)
    print("ppo %s: OK" % a.case)


if __name__ == "__main__":
    main()
