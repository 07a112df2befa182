#!/usr/bin/python3
"""Markdown table of `syncarm mc` output folders side by side (policy vs DLS).

    /usr/bin/python3 policy/eval/compare.py [LABEL=]DIR [[LABEL=]DIR ...] > table.md

A LABEL names the row's guidance (e.g. ppo-s1=docs/results/policy/ppo-s1/nominal);
without one the summary's guidance (policy, dls) is shown.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "export"))
from model_card import eval_line  # noqa: E402

print("| guidance | campaign | episodes | success | success gate | first entry mean / max [s] | longest inside mean [s] "
      "| tightest 100 % pos (hold 30 s) | tightest 100 % theta | singular stops |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
notes = []
for arg in sys.argv[1:]:
    label, d = arg.split("=", 1) if "=" in arg else (None, arg)
    line, extra, s, two = eval_line(d)
    name = label or s.get("guidance")
    if label:
        line = "| %s |%s" % (label, line.split("|", 2)[2])
    print(line)
    if extra:
        notes.append("- %s / %s: %s" % (name, s["campaign"], extra))
    notes.append("- %s / %s: %s" % (name, s["campaign"], two))
print()
print("\n".join(notes))
