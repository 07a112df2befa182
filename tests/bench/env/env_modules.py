#!/usr/bin/python3
"""Env-only throughput of two builds of syncarm_env, side by side (issue 14).
It prints figures and asserts nothing about time.

    /usr/bin/python3 tests/bench/env/env_modules.py BEFORE_DIR AFTER_DIR [REPEATS] [THREADS...]

Each DIR holds a syncarm_env*.so (e.g. build/default/python, or a copy of an
older build's). Every measurement is a fresh interpreter stepping a batch of
16 nominal envs with fixed random actions for 60 agent steps; the builds and
thread counts are alternated within each repeat, and the medians reported.
"""
import collections
import os
import statistics
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CODE = r'''
import sys, time, numpy as np
sys.path.insert(0, sys.argv[1]); import syncarm_env
n = 16
env = syncarm_env.BatchEnv(sys.argv[3], "nominal", n, int(sys.argv[2]), 1)
env.reset(1)
a = np.random.default_rng(0).uniform(-1, 1, (n, 7)).astype(np.float32)
for _ in range(5): env.step(a)
t = time.perf_counter(); k = 60
for _ in range(k): env.step(a)
print(n * k / (time.perf_counter() - t))
'''


def main():
    before, after = sys.argv[1], sys.argv[2]
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    threads = [int(t) for t in sys.argv[4:]] or [1, 2]
    cfg = os.path.join(ROOT, "sim", "models", "scenario.json")
    res = collections.defaultdict(list)
    for _ in range(repeats):
        for name, path in (("before", before), ("after", after)):
            for th in threads:
                out = subprocess.run([sys.executable, "-c", CODE, path, str(th), cfg], capture_output=True,
                                     text=True, check=True)
                res[(name, th)].append(float(out.stdout))
    for (name, th), v in res.items():
        print("%-6s threads=%d: median %6.0f agent steps/s (min %.0f, max %.0f, %d runs)" % (
            name, th, statistics.median(v), min(v), max(v), len(v)))
    for th in threads:
        print("after/before at %d thread(s): %.2fx" % (
            th, statistics.median(res[("after", th)]) / statistics.median(res[("before", th)])))
    for name in ("before", "after"):
        for th in threads[1:]:
            ratios = [b / a for a, b in zip(res[(name, threads[0])], res[(name, th)])]
            print("%s: %d threads / %d thread, per repeat: median %.2fx" % (name, th, threads[0],
                                                                              statistics.median(ratios)))


if __name__ == "__main__":
    main()
