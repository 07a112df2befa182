#!/usr/bin/python3
"""Before/after figures for Google Benchmark binaries on a noisy machine.

Runs ROUNDS rounds; in each, every binary once, one after the other, so a
burst of load hits all of them alike. Per binary and benchmark it prints the
median of the round medians (CPU time, the binary's own unit) with their
min-max, and each binary's ratio to the first with the min-max of the
per-round ratios, as a Markdown table (docs/determinism.md uses it).

    tests/bench/ab_rounds.py [--rounds 9] [--filter RE] [--min-time 0.1] BEFORE AFTER...
"""
import argparse
import collections
import json
import statistics
import subprocess
import sys


def round_medians(binary, pattern, min_time, repetitions):
    """{benchmark: median CPU time} of one run of one binary."""
    done = subprocess.run(
        [binary, f"--benchmark_filter={pattern}", f"--benchmark_min_time={min_time}",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
         "--benchmark_format=json"], capture_output=True, text=True, check=True)
    return {b["run_name"]: b["cpu_time"] for b in json.loads(done.stdout)["benchmarks"]
            if b.get("aggregate_name") == "median"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binaries", nargs="+", help="the first is the reference of the ratios")
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--filter", default=".")
    ap.add_argument("--min-time", type=float, default=0.1)
    ap.add_argument("--repetitions", type=int, default=5)
    args = ap.parse_args()

    times = collections.defaultdict(lambda: collections.defaultdict(list))
    for _ in range(args.rounds):
        for b in args.binaries:
            for name, t in round_medians(b, args.filter, args.min_time, args.repetitions).items():
                times[name][b].append(t)

    ref = args.binaries[0]
    print("| benchmark | " + " | ".join(args.binaries) + " | "
          + " | ".join(f"ratio {i + 2}/1" for i in range(len(args.binaries) - 1)) + " |")
    print("|---" * (2 * len(args.binaries)) + "|")
    for name, per in times.items():
        if any(len(per[b]) != args.rounds for b in args.binaries):
            sys.exit(f"ab_rounds: {name} is missing from a round of some binary")
        med = {b: statistics.median(per[b]) for b in args.binaries}
        cells = [f"{med[b]:.4g} ({min(per[b]):.4g}–{max(per[b]):.4g})" for b in args.binaries]
        for b in args.binaries[1:]:
            r = [x / y for x, y in zip(per[b], per[ref])]
            cells.append(f"{med[b] / med[ref]:.2f} ({min(r):.2f}–{max(r):.2f})")
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
