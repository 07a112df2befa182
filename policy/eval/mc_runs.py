"""What the result tables share: the syncarm-mc binary, and one campaign run into a
folder unless its summary.json is already there (collision_table.py, rta_table.py)."""
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CAMPAIGNS = ["nominal", "spin-error", "large-target", "mismatch", "nav-noise"]
PUBLIC_KEY = os.path.join(ROOT, "tests/data/keys/policy_test.pub")


def mc_binary():
    """$SYNCARM_BUILD/bin/syncarm-mc (default build/default); exits naming it when it is not built."""
    mc = os.path.join(os.environ.get("SYNCARM_BUILD", os.path.join(ROOT, "build/default")), "bin/syncarm-mc")
    if not os.access(mc, os.X_OK):
        raise SystemExit("%s is not built (toolchain/syncarm build)" % mc)
    return mc


def run_campaign(mc, a, campaign, out, options):
    """syncarm-mc with a.episodes, a.seed, a.jobs, no series, and `options`, into out (its log
    out.log); the wall time in s, 0 when out already holds a summary.json (read, not run)."""
    if os.path.exists(os.path.join(out, "summary.json")):
        return 0.0
    os.makedirs(os.path.dirname(out), exist_ok=True)
    cmd = [mc, "--campaign", campaign, "--episodes", str(a.episodes), "--seed", str(a.seed),
           "--jobs", str(a.jobs), "--series", "0", "--out", out] + options
    t = time.time()
    with open(out + ".log", "w") as log:
        subprocess.run(cmd, check=True, stdout=log, stderr=subprocess.STDOUT)
    return time.time() - t


def gate_config(out, position_m, angle_deg):
    """The scenario path of a copy of the tree's config whose success gate is (position_m, angle_deg),
    made in out by gate_config.sh."""
    return subprocess.run([os.path.join(ROOT, "policy/eval/gate_config.sh"), out, str(position_m), str(angle_deg)],
                          check=True, capture_output=True, text=True).stdout.strip()


def command_line(script):
    """The command that made a table, for its heading."""
    return " ".join(["policy/eval/" + script] + sys.argv[1:])
