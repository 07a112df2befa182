#!/usr/bin/python3
"""Markdown table of `syncarm mc` output folders side by side (policy vs DLS).

    /usr/bin/python3 policy/eval/compare.py DIR [DIR ...] > table.md
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "export"))
from model_card import eval_line  # noqa: E402

print("| guidance | campaign | episodes | success | success gate | first entry mean / max [s] | longest inside mean [s] "
      "| tightest 100 % pos (hold 30 s) | tightest 100 % theta | singular stops |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
notes = []
for d in sys.argv[1:]:
    line, extra, s, two = eval_line(d)
    print(line)
    if extra:
        notes.append("- %s / %s: %s" % (s.get("guidance"), s["campaign"], extra))
    notes.append("- %s / %s: %s" % (s.get("guidance"), s["campaign"], two))
print()
print("\n".join(notes))
