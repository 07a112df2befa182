#!/usr/bin/python3
"""The run-time assurance campaign tools (issue 28), label `python`:
- faulty_images.py: both images pass the flight acceptance check; sign-flip is
  the shipped image with the output layer's W and b negated and every other
  byte of the payload the same; random keeps the shape and normalization and
  every weight within PyTorch's default bound 1/sqrt(in);
- BatchEnv.expert_goal_shift: the DLS expert aiming 12 cm past its goal
  touches the face (a contact ends the episode); the same episodes at shift 0
  do not, over the same steps;
- rta_table.py end to end on 3 episodes: the guard is on exactly where asked
  (campaign.json, episodes.csv), the sign-flipped policy touches the face
  without it and not with it, and the table is written.

    rta_tools_test.py --build-dir BUILD
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
PY = sys.executable
PUB = os.path.join(ROOT, "tests/data/keys/policy_test.pub")


def run(cmd, env=None):
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, env=env)


def payload(path):
    b = open(path, "rb").read()
    return np.frombuffer(b, "<f4", (len(b) - 196) // 4, 128)


def check_images(build, out):
    env = dict(os.environ, SYNCARM_BUILD=build)
    shipped = os.path.join(ROOT, "policy/images/ppo-s1.img")
    run([PY, os.path.join(ROOT, "policy/eval/faulty_images.py"), "--out", out, "--image", shipped], env)
    for name in ("random", "sign-flip"):
        run([os.path.join(build, "bin/syncarm-image"), "verify", "--public", PUB, os.path.join(out, name + ".img")])
    m = json.load(open(os.path.splitext(shipped)[0] + ".manifest.json"))
    sizes = [L["out"] * L["in"] + L["out"] for L in m["layers"]]
    last = sum(sizes[:-1]) + 64  # the output layer's first float (after offsets and scales)
    a, f, r = payload(shipped), payload(os.path.join(out, "sign-flip.img")), payload(os.path.join(out, "random.img"))
    assert np.array_equal(f[:last], a[:last]), "sign-flip changed more than the output layer"
    assert np.array_equal(f[last:], -a[last:]), "sign-flip's output layer is not the negated one"
    assert np.array_equal(r[:64], a[:64]), "random changed the normalization"
    at = 64
    for L in m["layers"]:
        n = L["out"] * L["in"] + L["out"]
        assert np.abs(r[at:at + n]).max() <= 1.0 / np.sqrt(L["in"]) + 1e-7, L
        at += n
    assert not np.array_equal(r[64:], a[64:])


def check_expert_shift(build):
    sys.path.insert(0, os.path.join(ROOT, "policy/train"))
    import envs
    se = envs.import_env(build)
    ended = {}
    for shift in (0.0, 0.12):
        e = se.BatchEnv(envs.SCENARIO, "nominal", 2, 1, 1)
        e.expert_goal_shift = shift
        assert e.expert_goal_shift == shift
        e.reset(1)
        contact = 0
        for _ in range(300):
            _, _, term, _, info = e.step(e.expert_actions().astype(np.float32))
            contact += int(np.count_nonzero(term & (info["episode_collision"] == 1)))
        ended[shift] = contact
    print("expert contacts in 300 steps x 2 envs: shift 0: %d, shift 0.12 m: %d" % (ended[0.0], ended[0.12]))
    assert ended[0.0] == 0, "the true DLS expert keeps its stand-off"
    assert ended[0.12] >= 1, "the shifted expert never touched the face"


def check_table(build, out):
    env = dict(os.environ, SYNCARM_BUILD=build)
    run([PY, os.path.join(ROOT, "policy/eval/rta_table.py"), "--out", out, "--episodes", "3", "--jobs", "2",
         "--faulty", "sign-flip", "--campaign", "nominal"], env)
    for rta, want in (("off", False), ("on", True)):
        d = os.path.join(out, "sign-flip", "nominal-rta-" + rta)
        assert json.load(open(os.path.join(d, "campaign.json")))["rta"] is want, d
        rows = list(csv.DictReader(open(os.path.join(d, "episodes.csv"))))
        assert all(r["rta_guarded"] == ("1" if want else "0") for r in rows), d
        s = json.load(open(os.path.join(d, "summary.json")))
        if want:
            assert s["terminated_collision"] == 0, "the guard let the flipped policy touch"
            assert s["rta"]["switched_episodes"] == 3, s["rta"]
        else:
            assert s["terminated_collision"] >= 1, "the flipped policy alone never touched"
    text = open(os.path.join(out, "rta_table.md")).read()
    assert "| sign-flip | on | 0 |" in text, text


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", required=True)
    a = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="syncarm_rta_tools_") as tmp:
        check_images(a.build_dir, os.path.join(tmp, "images"))
        check_expert_shift(a.build_dir)
        check_table(a.build_dir, os.path.join(tmp, "table"))
    print("rta_tools_test: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
