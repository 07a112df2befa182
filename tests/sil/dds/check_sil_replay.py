#!/usr/bin/python3
"""The SIL's replay (syncarm-sim's OUT/replay.csv, the launcher's replay.json)
equals the runner's (`syncarm mc`) for the same seed and campaign.

    check_sil_replay.py --sil SYNCARM_SIL --mc SYNCARM_MC --work DIR

One 6 s episode (20 agent steps, a shortened scenario file for both) over the
DDS joint path, where the SIL reproduces the runner bit for bit: every row's
fields but the saturation counters (time, plant state, goal, EE pose, errors,
the collision truth's clearance and its place) must be the same text, and
replay.json the same bytes. The 3 saturation fields are empty in the
SIL (the FSW's controller clamps, the sim does not see it; the FSW's counters
are in telemetry.csv at 1 Hz) and present in the runner's. The DDS domain is
claimed as the gtest SIL fixtures claim theirs (tests/support/sil_slot.hpp: an
flock on /tmp/syncarm-sil-slots/domain-D.lock). Fails, never skips.
"""

import argparse
import fcntl
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[3]
SATURATION = ("sat_base_torque_ticks", "sat_base_force_ticks", "sat_joint_torque_ticks")


def fail(msg):
    print("check_sil_replay: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def claim_domain():
    d = pathlib.Path(tempfile.gettempdir()) / "syncarm-sil-slots"
    d.mkdir(exist_ok=True)
    for domain in range(1, 233):
        f = open(d / ("domain-%d.lock" % domain), "a+")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return domain, f  # held until the process exits
        except BlockingIOError:
            f.close()
    fail("all SIL slots in %s are taken" % d)


def run(cmd, what):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=150)
    if r.returncode != 0:
        fail("%s exited %d:\n%s" % (what, r.returncode, (r.stdout + r.stderr)[-3000:]))
    return r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sil", required=True)
    ap.add_argument("--mc", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    src = ROOT / "sim/models/scenario.json"
    cfg = json.loads(src.read_text())
    cfg["flight_config"] = str((src.parent / cfg["flight_config"]).resolve())
    cfg["scenario"]["episode_s"] = 6.0
    scenario = work / "scenario.json"
    scenario.write_text(json.dumps(cfg, indent=1))
    seed = "3"
    run([a.mc, "--guidance", "dls", "--episodes", "1", "--series", "1", "--seed", seed, "--jobs",
         "1", "--config", scenario, "--out", work / "mc"], "syncarm mc")
    domain, lock = claim_domain()
    out = run([a.sil, "--seed", seed, "--config", scenario, "--joint-bus", "dds",
               "--domain", domain, "--run-id", domain, "--out", work / "sil"], "syncarm sil")
    lock.close()
    if "bit-identical" not in out:
        fail("the SIL episode is not bit-identical to the reference:\n" + out)
    mc = (work / "mc/replay.csv").read_text().splitlines()
    sil = (work / "sil/replay.csv").read_text().splitlines()
    if len(mc) != 62 or len(sil) != len(mc):
        fail("rows: runner %d, SIL %d; want 62 (header + t = 0.0 .. 6.0)" % (len(mc), len(sil)))
    if mc[0] != sil[0]:
        fail("headers differ:\n%s\n%s" % (mc[0], sil[0]))
    header = mc[0].split(",")
    sat = [header.index(c) for c in SATURATION]
    same = [j for j in range(len(header)) if j not in sat]
    for i, (m, s) in enumerate(zip(mc[1:], sil[1:]), start=1):
        mf, sf = m.split(","), s.split(",")
        if len(mf) != len(header) or len(sf) != len(header):
            fail("row %d: %d / %d fields, want %d" % (i, len(mf), len(sf), len(header)))
        diff = [header[j] for j in same if mf[j] != sf[j]]
        if diff:
            fail("row %d differs in %s:\nrunner %s\nSIL    %s" % (i, diff, m, s))
        if [sf[j] for j in sat] != [""] * len(sat) or "" in [mf[j] for j in sat]:
            fail("row %d: saturation fields runner %s, SIL %s (want counts, empty)" %
                 (i, [mf[j] for j in sat], [sf[j] for j in sat]))
    if (work / "mc/replay.json").read_bytes() != (work / "sil/replay.json").read_bytes():
        fail("replay.json differs between the runner and the SIL")
    print("check_sil_replay: %d rows equal to the runner's (%d of %d fields; saturation: "
          "telemetry), replay.json identical" % (len(mc) - 1, len(same), len(header)))


if __name__ == "__main__":
    main()
