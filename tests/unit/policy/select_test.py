#!/usr/bin/python3
"""Selection by flying (policy/eval/select_by_flying.py, issue 29), label `unit`:

  rule        on made-up rows: a checkpoint with a contact or a campaign
              below the gate never wins while one qualifies; among those
              that qualify the lowest mean first entry wins; with none, the
              highest smallest success rate (a never-entered campaign's -1
              first entry never wins a tie).
  end to end  a short ppo.py run with two kept snapshots: each is exported,
              signed and flown on both campaigns (1 episode each); flown.csv
              has a row per snapshot and campaign with the training return
              at its steps, selection.json names a flown checkpoint;
              training_table.py prints that run's steps, seed and pick.
  gates       gates_table.py's CAMPAIGN:GATE runs that gate alone and
              refuses an unknown gate.

    select_test.py --build-dir BUILD
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "policy/eval"))
import gates_table  # noqa: E402
import select_by_flying as sbf  # noqa: E402

C = ["nominal", "spin-error"]


def rows(name, succ, entry, contacts=(0, 0)):
    return [{"checkpoint": name, "campaign": c, "success_rate": s, "first_entry_mean_s": e, "contacts": k}
            for c, s, e, k in zip(C, succ, entry, contacts)]


def check_rule():
    r = (rows("slow", (1.0, 0.99), (90, 110)) + rows("fast", (0.99, 0.98), (30, 40)) +
         rows("fastest-but-loose", (1.0, 0.90), (10, 10)) + rows("touches", (1.0, 1.0), (5, 5), (0, 1)))
    s = sbf.select(r, C, 0.97)
    assert s["checkpoint"] == "fast" and abs(s["mean_first_entry_s"] - 35) < 1e-12, s
    r = rows("a", (0.5, 0.6), (100, 100)) + rows("b", (0.7, 0.6), (50, 60)) + rows("never", (0.6, 0.0), (-1, -1))
    s = sbf.select(r, C, 0.97)
    assert s["checkpoint"] == "b" and "none meets" in s["why"], s
    s = sbf.select(rows("x", (0.0, 0.0), (-1, -1)) + rows("y", (0.0, 0.0), (300, 200)), C, 0.97)
    assert s["checkpoint"] == "y", s


def check_end_to_end(build, tmp):
    run = os.path.join(tmp, "run")
    subprocess.run([sys.executable, os.path.join(ROOT, "policy/train/ppo.py"), "--out", run, "--build-dir", build,
                    "--seed", "2", "--quiet", "--n-envs", "4", "--rollout", "64", "--norm-warmup", "256",
                    "--checkpoint-every", "2", "--total-steps", "2048", "--keep-every-s", "1e-9",
                    "--precision-weight", "0.3", "--clearance-weight", "0.2", "--termination-penalty", "-30"],
                   check=True, stdout=subprocess.DEVNULL)
    env = dict(os.environ, SYNCARM_BUILD=build)
    subprocess.run([sys.executable, os.path.join(ROOT, "policy/eval/select_by_flying.py"), run, "--episodes", "1",
                    "--jobs", "1"], check=True, env=env, stdout=subprocess.DEVNULL)
    flown = list(csv.DictReader(open(os.path.join(run, "flown.csv"))))
    names = sorted({r["checkpoint"] for r in flown})
    assert len(names) >= 2 and "final" in names, names
    assert len(flown) == 2 * len(names) and {r["campaign"] for r in flown} == set(C), flown
    for r in flown:
        assert int(r["episodes"]) == 1 and r["train_return_64"] != "", r
    sel = json.load(open(os.path.join(run, "selection.json")))
    assert sel["checkpoint"] in names and sel["seed"] == 20261225, sel
    assert os.path.getsize(os.path.join(run, "flown.png")) > 0
    table = subprocess.run([sys.executable, os.path.join(ROOT, "policy/eval/training_table.py"), "r=" + run],
                           check=True, capture_output=True, text=True).stdout.splitlines()
    steps = json.load(open(os.path.join(run, "summary.json")))["ppo_steps"]
    assert len(table) == 3 and table[2].startswith("| r | 2 | %.2f M |" % (steps / 1e6)), table
    assert "`%s`" % sel["checkpoint"] in table[2], table


def check_gates():
    assert gates_table.campaign_gates("nominal") == ("nominal", ["5cm5deg", "2cm2deg"])
    assert gates_table.campaign_gates("spin-error:2cm2deg") == ("spin-error", ["2cm2deg"])
    try:
        gates_table.campaign_gates("nominal:3cm")
    except SystemExit as e:
        assert "unknown gate" in str(e), e
    else:
        raise AssertionError("an unknown gate was accepted")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", required=True)
    a = p.parse_args()
    check_rule()
    check_gates()
    with tempfile.TemporaryDirectory() as tmp:
        check_end_to_end(os.path.abspath(a.build_dir), tmp)
    print("select_by_flying: OK")


if __name__ == "__main__":
    main()
