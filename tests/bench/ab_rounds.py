#!/usr/bin/python3
"""Before/after figures for Google Benchmark binaries on a noisy machine.

Runs ROUNDS rounds; in each, every binary once, one after the other, so a
burst of load hits all of them alike. Per binary and benchmark it prints the
median of the round medians (CPU time, the binary's own unit) with their
min-max, and each binary's ratio to the first with the min-max of the
per-round ratios, as a Markdown table (docs/determinism.md uses it). A row
with manual time (its name ends in /manual_time, e.g. bench_nn's
ComputedBound) is its real time: that is the figure it sets; its CPU time is
only the cost of its empty loop.

--ratio A/B adds, per binary, the median and min-max over the rounds of
benchmark A's time over benchmark B's in the same round (names before the
first '/'), e.g. --ratio FlightEngine/ComputedBound.

    tests/bench/ab_rounds.py [--rounds 9] [--filter RE] [--min-time 0.1] [--ratio A/B] BEFORE AFTER...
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
    return {b["run_name"]: b["real_time" if b["run_name"].endswith("/manual_time") else "cpu_time"]
            for b in json.loads(done.stdout)["benchmarks"] if b.get("aggregate_name") == "median"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binaries", nargs="+", help="the first is the reference of the ratios")
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--filter", default=".")
    ap.add_argument("--min-time", type=float, default=0.1)
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--ratio", help="A/B: per binary, A's time over B's, round by round")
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
    if args.ratio:
        num, den = args.ratio.split("/")
        pick = lambda short: next(n for n in times if n.split("/")[0] == short)
        cells = []
        for b in args.binaries:
            r = [x / y for x, y in zip(times[pick(num)][b], times[pick(den)][b])]
            cells.append(f"{statistics.median(r):.2f} ({min(r):.2f}–{max(r):.2f})")
        print(f"| {args.ratio} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
