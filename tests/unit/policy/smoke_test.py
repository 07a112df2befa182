#!/usr/bin/python3
"""CI smoke test of the ground training chain (issue 6), label `unit`:
train a few thousand env steps (a DLS behaviour-cloning warm start, then
PPO), export a signed image, load it in the flight engine
(syncarm-policy-check: sim::loadPolicy with the flight acceptance check) and
check that the engine reproduces the PyTorch actor's mean on 1,000 random
observations to 1e-5. Also resumes the run from its checkpoint.

    smoke_test.py --build-dir BUILD
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
PY = sys.executable


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def check_blas():
    """The trainer refuses the reference BLAS and this machine has a fast one."""
    sys.path.insert(0, os.path.join(ROOT, "policy/train"))
    import blas
    reference = "7f0-7f1 r-xp 0 08:01 42 /usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0\n"
    try:
        blas.require_fast_blas(reference)
        raise AssertionError("the reference BLAS was accepted")
    except SystemExit as e:
        assert blas.PACKAGE in str(e), e
    assert any("openblas" in p for p in blas.require_fast_blas()), "no OpenBLAS under torch"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", required=True)
    a = p.parse_args()
    b = os.path.abspath(a.build_dir)
    check_blas()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        train = [PY, os.path.join(ROOT, "policy/train/ppo.py"), "--out", out, "--seed", "3",
                 "--build-dir", b, "--n-envs", "4", "--env-threads", "2", "--rollout", "64",
                 "--bc-iters", "1", "--bc-steps", "64", "--bc-updates", "10", "--bc-batch", "128",
                 "--norm-warmup", "256", "--checkpoint-every", "1", "--quiet"]
        run(train + ["--total-steps", "1024"])
        s = json.load(open(os.path.join(out, "summary.json")))
        assert s["ppo_steps"] == 1024 and s["bc_steps"] == 256, s
        run(train + ["--total-steps", "2048", "--resume"])  # resumable
        s = json.load(open(os.path.join(out, "summary.json")))
        assert s["ppo_steps"] == 2048 and s["iterations"] == 8, s
        for f in ("progress.csv", "episodes.csv", "reward.png", "checkpoint.pt", "checkpoint_bc.pt"):
            assert os.path.exists(os.path.join(out, f)), f
        img = os.path.join(tmp, "smoke.img")
        run([PY, os.path.join(ROOT, "policy/export/export.py"), "--checkpoint",
             os.path.join(out, "checkpoint.pt"), "--key", os.path.join(ROOT, "tests/data/keys/policy_test.sec"),
             "--out", img, "--build-dir", b])
        run([os.path.join(b, "bin", "syncarm-image"), "verify", "--public",
             os.path.join(ROOT, "tests/data/keys/policy_test.pub"), img])
        run([os.path.join(b, "bin", "syncarm-policy-check"), "--image", img, "--golden",
             os.path.join(tmp, "smoke.golden.bin"), "--public",
             os.path.join(ROOT, "tests/data/keys/policy_test.pub"), "--tol", "1e-5"])
        # A wrong key must be refused by the flight check.
        r = subprocess.run([os.path.join(b, "bin", "syncarm-policy-check"), "--image", img, "--golden",
                            os.path.join(tmp, "smoke.golden.bin"), "--public",
                            os.path.join(ROOT, "tests/data/keys/untrusted_test.pub")])
        assert r.returncode == 1, r.returncode
    print("policy smoke test: OK")


if __name__ == "__main__":
    main()
