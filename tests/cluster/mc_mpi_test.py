#!/usr/bin/python3
"""syncarm-mc on MPI (issue 17): the same bytes for any number of ranks, and
a campaign whose rank was killed finishes with --resume as if nothing happened.

    mc_mpi_test.py --mc build/default/bin/syncarm-mc --work DIR --case identity|resume

identity: DLS, 12 episodes of 150 s, under `mpirun -np N` for N = 1, 2, 4 and
  2 ranks x 2 threads, plus the shipped policy on 2 ranks: episodes.csv,
  series.csv, replay.csv, replay.json and summary.json byte-identical to
  `syncarm-mc --jobs 1`.
resume: the same campaign on 2 ranks; once the journal holds 3 episodes one
  rank is killed with SIGKILL (rank 1, a worker; then, in a second run, rank
  0, the journal's writer); `mpirun --resume` finishes it. The final files
  equal the uninterrupted run's, run.json shows that the journal's episodes
  were kept and only the rest ran, and no episode is lost or duplicated.
Fails (never skips) when mpirun is missing.
"""

import argparse
import json
import os
import pathlib
import shutil
import signal
import struct
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
FILES = ("episodes.csv", "series.csv", "replay.csv", "replay.json", "summary.json")
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]
EPISODES = 12


def fail(msg):
    print("mc_mpi_test: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def short_scenario(work):
    """The shipped scenario with 150 s episodes (the flight table by absolute path)."""
    src = ROOT / "sim/models/scenario.json"
    cfg = json.loads(src.read_text())
    cfg["flight_config"] = str((src.parent / cfg["flight_config"]).resolve())
    cfg["scenario"]["episode_s"] = 150.0
    out = work / "scenario.json"
    out.write_text(json.dumps(cfg, indent=1))
    return out


def run(cmd, log, check=True):
    with open(log, "w") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, timeout=300).returncode
    if check and rc != 0:
        fail("%s exited %d (log: %s)" % (" ".join(map(str, cmd)), rc, log))
    return rc


def same_files(ref, out, what):
    for f in FILES:
        if (ref / f).read_bytes() != (out / f).read_bytes():
            fail("%s: %s differs from the --jobs 1 run" % (what, f))
    h = json.loads((out / "summary.json").read_text())["campaign_hash"]
    print("  %-34s campaign hash %s, files identical" % (what, h))
    return h


def journal_records(out):
    """Episode indices of the complete frames in out/journal (magic, length, payload, CRC)."""
    idx = []
    jd = out / "journal"
    for p in sorted(jd.glob("*.bin")) if jd.exists() else []:
        b = p.read_bytes()
        at = 0
        while at + 8 <= len(b):
            magic, length = struct.unpack_from("<II", b, at)
            if magic != 0x34434D53 or at + 8 + length + 4 > len(b):
                break
            idx.append(struct.unpack_from("<Q", b, at + 8)[0])
            at += 8 + length + 4
    return idx


def rank_pid(out, rank):
    """The pid of the syncarm-mc of `rank` writing to `out` (from /proc)."""
    for d in pathlib.Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            cmd = (d / "cmdline").read_bytes().split(b"\0")
            env = (d / "environ").read_bytes().split(b"\0")
        except OSError:
            continue
        if str(out).encode() in cmd and b"OMPI_COMM_WORLD_RANK=%d" % rank in env:
            return int(d.name)
    return None


def case_identity(mc, campaign, work):
    ref = work / "ref"
    run([mc, *campaign, "--jobs", "1", "--out", ref], work / "ref.log")
    print("  %-34s campaign hash %s" % ("--jobs 1 (reference)",
                                        json.loads((ref / "summary.json").read_text())["campaign_hash"]))
    for n, jobs in ((1, 1), (2, 1), (4, 1), (2, 2)):
        out = work / ("np%d_j%d" % (n, jobs))
        run([*MPIRUN, "-np", str(n), mc, *campaign, "--jobs", str(jobs), "--out", out], work / (out.name + ".log"))
        info = json.loads((out / "run.json").read_text())
        if info["ranks"] != n or info["episodes_run"] != EPISODES:
            fail("%s: run.json says %d ranks, %d episodes" % (out.name, info["ranks"], info["episodes_run"]))
        same_files(ref, out, "mpirun -np %d, --jobs %d" % (n, jobs))
    # The flight NN engine on every rank: the shipped policy, 4 episodes.
    policy = ["--guidance", "policy", "--image", str(ROOT / "policy/images/ppo-s1.img"), "--campaign", "nominal",
              "--episodes", "4", "--seed", "3", "--series", "1", *campaign[campaign.index("--config"):]]
    pref = work / "policy_ref"
    run([mc, *policy, "--jobs", "1", "--out", pref], work / "policy_ref.log")
    pout = work / "policy_np2"
    run([*MPIRUN, "-np", "2", mc, *policy, "--jobs", "1", "--out", pout], work / "policy_np2.log")
    same_files(pref, pout, "policy, mpirun -np 2")


def kill_and_resume(mc, campaign, work, ref, victim):
    out = work / ("killed_rank%d" % victim)
    shutil.rmtree(out, ignore_errors=True)
    cmd = [*MPIRUN, "-np", "2", mc, *campaign, "--jobs", "1", "--out", out]
    log = open(work / (out.name + ".log"), "w")
    job = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    deadline = time.monotonic() + 120
    pid = None
    while pid is None or len(journal_records(out)) < 3:
        if job.poll() is not None:
            fail("the campaign ended (rc %s) before the kill: nothing to resume" % job.returncode)
        if time.monotonic() > deadline:
            os.killpg(job.pid, signal.SIGKILL)
            fail("no rank %d found, or the journal never held 3 episodes" % victim)
        pid = pid or rank_pid(out, victim)  # found before the wait: the kill lands at once
        time.sleep(0.01)
    at_kill = len(journal_records(out))
    os.kill(pid, signal.SIGKILL)
    rc = job.wait(timeout=120)
    kept = journal_records(out)
    print("  rank %d (pid %d) killed with %d episodes in the journal, %d when mpirun ended (rc %d)"
          % (victim, pid, at_kill, len(kept), rc))
    if rc == 0:
        fail("mpirun exited 0 after a rank was killed")
    if len(set(kept)) >= EPISODES:
        fail("every episode finished before the kill took effect: the resume would test nothing")
    if (out / "summary.json").exists():
        fail("a killed campaign wrote its final files")
    run([*MPIRUN, "-np", "2", mc, *campaign, "--jobs", "1", "--resume", "--out", out], work / (out.name + "_resume.log"))
    info = json.loads((out / "run.json").read_text())
    kept_unique = len(set(kept))
    if info["episodes_from_journal"] != kept_unique or info["episodes_run"] != EPISODES - kept_unique:
        fail("run.json: %d from the journal, %d run; expected %d and %d"
             % (info["episodes_from_journal"], info["episodes_run"], kept_unique, EPISODES - kept_unique))
    final = journal_records(out)
    if sorted(set(final)) != list(range(EPISODES)) or len(final) != EPISODES + len(kept) - kept_unique:
        fail("journal after the resume: episodes %s" % sorted(final))
    same_files(ref, out, "killed rank %d, then --resume" % victim)


def case_resume(mc, campaign, work):
    ref = work / "ref"
    run([mc, *campaign, "--jobs", "1", "--out", ref], work / "ref.log")
    for victim in (1, 0):
        kill_and_resume(mc, campaign, work, ref, victim)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mc", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--case", choices=("identity", "resume"), required=True)
    a = ap.parse_args()
    if shutil.which("mpirun") is None:
        fail("mpirun not found: apt-get install openmpi-bin (toolchain/bootstrap)")
    work = pathlib.Path(a.work).resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    campaign = ["--guidance", "dls", "--campaign", "nominal", "--episodes", str(EPISODES), "--seed", "11",
                "--series", "2", "--config", str(short_scenario(work))]
    {"identity": case_identity, "resume": case_resume}[a.case](os.path.abspath(a.mc), campaign, work)
    print("mc_mpi_test: %s PASSED" % a.case)


if __name__ == "__main__":
    main()
