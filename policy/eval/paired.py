#!/usr/bin/python3
"""Episode-by-episode comparison of two `syncarm mc` runs of the same
campaign and seed (episode i is the same scenario in both), over the first
min(n_a, n_b) episodes.

    /usr/bin/python3 policy/eval/paired.py DIR_A DIR_B [--names A B]
"""
import argparse
import csv
import os


def load(d):
    return list(csv.DictReader(open(os.path.join(d, "episodes.csv"))))


p = argparse.ArgumentParser()
p.add_argument("a")
p.add_argument("b")
p.add_argument("--names", nargs=2, default=None)
a = p.parse_args()
ra, rb = load(a.a), load(a.b)
n = min(len(ra), len(rb))
assert all(ra[i]["seed"] == rb[i]["seed"] for i in range(n)), "not the same scenarios"
names = a.names or [a.a, a.b]
print("| image | episodes | success | first entry mean [s] | mean reward | median / max tightest pos (hold 30 s) [m] | max tightest theta [deg] |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for name, r in zip(names, (ra[:n], rb[:n])):
    tp = sorted(float(x["tight_pos_m_hold30"]) for x in r)
    print("| %s | %d | %d/%d | %.2f | %.3f | %.4f / %.4f | %.3f |" % (
        name, n, sum(int(x["success"]) for x in r), n, sum(float(x["first_entry_s"]) for x in r) / n,
        sum(float(x["reward_sum"]) for x in r) / n, tp[n // 2], tp[-1],
        max(float(x["tight_theta_deg_hold30"]) for x in r)))
