#!/usr/bin/python3
"""SIL speed, before and after, on a noisy machine (issue 30).

Flies whole lockstep SIL episodes with each BIN folder's syncarm-sil (and
the syncarm-fsw, -sim and -bridge beside it), one after the other for every
seed and joint path, so a burst of load hits every build alike. Prints one
line per run, then a Markdown table per joint path and build: the median x
real time over the runs with its min-max, the median of the runs' exchange
p50 and p99 (us per tick, as syncarm-sim measures them), p99 / p50, and each
build's ratio to the first (the median of the per-run ratios). The state
hash of every run must be the same for a seed in every build: the speed-up
must not change a bit (the exit status is 1 when one differs).

    tests/bench/sil/ab_sil.py BIN[::ARGS] [BIN[::ARGS]...] [--seeds 1 2 3 4 5]
                              [--paths dds udp] [--image IMG] [--steps N] [--prefix CMD]

BIN::ARGS flies BIN's syncarm-sil with ARGS added (e.g. 'build/default/bin::--spin-us 50'),
so one build's settings compare side by side too.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
PATH_ARGS = {"dds": ["--joint-bus", "dds"], "udp": ["--joint-bus", "can", "--can-transport", "udp"]}
FIELDS = {"xrt": r"^x real time\s+(\S+)", "p50": r"^exchange/tick p50 \(us\)\s+(\S+)",
          "p99": r"^exchange/tick p99 \(us\)\s+(\S+)", "hash": r"^state hash\s+(\S+)"}


def fly(build, seed, path, image, steps, prefix, out):
    binary, _, extra = build.partition("::")
    cmd = prefix + [os.path.join(binary, "syncarm-sil"), "--seed", str(seed), "--no-reference",
                    "--out", out] + PATH_ARGS[path] + extra.split()
    if image:
        cmd += ["--image", image]
    if steps:
        cmd += ["--steps", str(steps)]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    got = {}
    for key, pattern in FIELDS.items():
        m = re.search(pattern, text, re.M)
        if not m:
            raise SystemExit(f"ab_sil: no '{key}' in the report of {' '.join(cmd)}")
        got[key] = m.group(1) if key == "hash" else float(m.group(1))
    return got


def span(values, fmt):
    return f"{fmt % statistics.median(values)} ({fmt % min(values)}–{fmt % max(values)})"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bins", nargs="+", help="folders holding syncarm-sil and its processes; the first is the reference")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--paths", nargs="+", default=["dds", "udp"], choices=sorted(PATH_ARGS))
    ap.add_argument("--image", default=os.path.join(ROOT, "policy", "images", "ppo-r1.img"),
                    help="policy image to fly ('' for DLS)")
    ap.add_argument("--steps", type=int, default=0, help="agent steps (0: whole episodes)")
    ap.add_argument("--prefix", default="", help="command run before each syncarm-sil, e.g. 'chrt -f 10'")
    a = ap.parse_args()
    prefix = a.prefix.split()
    with open("/proc/loadavg") as f:
        print(f"host: {os.cpu_count()} CPUs, load average {' '.join(f.read().split()[:3])}")
    runs = {}  # (path, bin) -> list of results, in seed order
    hashes_ok = True
    with tempfile.TemporaryDirectory(prefix="syncarm-ab-sil.") as tmp:
        for seed in a.seeds:
            for path in a.paths:
                seen = set()
                for b in a.bins:
                    r = fly(b, seed, path, a.image, a.steps, prefix, os.path.join(tmp, "out"))
                    runs.setdefault((path, b), []).append(r)
                    seen.add(r["hash"])
                    print(f"seed {seed} {path} {b}: {r['xrt']:.1f}x real time, exchange p50 {r['p50']:.1f} us, "
                          f"p99 {r['p99']:.1f} us, state hash {r['hash']}", flush=True)
                if len(seen) != 1:
                    print(f"seed {seed} {path}: the state hashes differ: {sorted(seen)}")
                    hashes_ok = False
    for path in a.paths:
        ref = runs[(path, a.bins[0])]
        print(f"\n{path}, {len(a.seeds)} seeds:\n")
        print("| build | x real time, median (min–max) | exchange p50, us | p99, us | p99 / p50 | x real time / first |")
        print("| --- | --- | --- | --- | --- | --- |")
        for b in a.bins:
            rs = runs[(path, b)]
            ratio = statistics.median(r["xrt"] / q["xrt"] for r, q in zip(rs, ref))
            print(f"| {b} | {span([r['xrt'] for r in rs], '%.1f')} | {span([r['p50'] for r in rs], '%.1f')} | "
                  f"{span([r['p99'] for r in rs], '%.1f')} | {statistics.median(r['p99'] / r['p50'] for r in rs):.2f} | "
                  f"{ratio:.2f} |")
    with open("/proc/loadavg") as f:
        print(f"\nload average after: {' '.join(f.read().split()[:3])}")
    return 0 if hashes_ok else 1


if __name__ == "__main__":
    sys.exit(main())
