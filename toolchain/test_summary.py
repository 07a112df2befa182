#!/usr/bin/python3
"""Per-label summary of one ctest run, printed after ctest's own.

usage: test_summary.py [--json FILE] BUILD_DIR JUNIT_XML OPT_IN_LABEL...

Reads the registered tests and their labels (ctest --show-only=json-v1) and
the results (ctest --output-junit). Prints, per label, the tests registered,
passed, failed, skipped, not run for a CPU feature, and not run; then the
opt-in labels left out. --json writes the same counts per label (.ci/run's
phase table reads them).

Exits 1 when a test outside the opt-in labels was skipped or not run: a test
that cannot run must say so by failing, never by skipping in silence. The
one exception is a test that skipped because this CPU lacks a feature and no
emulator here has it: it prints "[cpu] not run: needs FEATURE"
(tests/unit/fsw/nn/test_mlp_bits_isa.cpp) and is listed by that feature. A
missing package still fails.
"""
import argparse
import json
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

CPU_NOT_RUN = re.compile(r"\[cpu\] not run: needs (\w+)")


def registered(build_dir):
    out = subprocess.run(["ctest", "--test-dir", build_dir, "--show-only=json-v1"],
                         check=True, capture_output=True, text=True).stdout
    labels = {}
    for t in json.loads(out)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        labels[t["name"]] = props.get("LABELS", ["(none)"])
    return labels


def results(junit):
    """{test: status}, and {test: CPU feature} for those not run for one."""
    status, needs = {}, {}
    for case in ET.parse(junit).getroot().iter("testcase"):
        name = case.get("name")
        if case.find("failure") is not None or case.get("status") == "fail":
            status[name] = "failed"
        elif case.find("skipped") is not None or case.get("status") in ("notrun", "disabled"):
            out = case.findtext("system-out") or ""
            cpu = CPU_NOT_RUN.search(out)
            status[name] = "no cpu" if cpu else "skipped"
            if cpu:
                needs[name] = cpu.group(1)
        else:
            status[name] = "passed"
    return status, needs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    ap.add_argument("build_dir")
    ap.add_argument("junit")
    ap.add_argument("opt_in", nargs="*")
    a = ap.parse_args()
    opt_in = set(a.opt_in)
    labels = registered(a.build_dir)
    status, needs = results(a.junit)
    cols = ["tests", "passed", "failed", "skipped", "no cpu", "not run"]
    rows = {}
    for name, labs in labels.items():
        for lab in labs:
            row = rows.setdefault(lab, dict.fromkeys(cols, 0))
            row["tests"] += 1
            row[status.get(name, "not run")] += 1
    print("\nsyncarm test: tests per label")
    print("  %-10s" % "label" + "".join("%9s" % c for c in cols))
    for lab in sorted(rows):
        note = "   (opt-in)" if lab in opt_in else ""
        print("  %-10s" % lab + "".join("%9d" % rows[lab][c] for c in cols) + note)
    silent = sorted(n for n, labs in labels.items()
                    if status.get(n, "not run") == "skipped" and not set(labs) & opt_in)
    counts = {s: sum(1 for v in status.values() if v == s)
              for s in ("passed", "failed", "skipped", "no cpu")}
    left_out = {lab: [n for n, labs in labels.items() if lab in labs and n not in status]
                for lab in sorted(opt_in)}
    print("syncarm test: %d run: %d passed, %d failed, %d skipped, %d not run for a CPU feature" %
          (len(status), counts["passed"], counts["failed"], counts["skipped"], counts["no cpu"]))
    for feature in sorted(set(needs.values())):
        names = sorted(n for n, f in needs.items() if f == feature)
        print("syncarm test: not run: needs %s (this CPU lacks it; no emulator here has it): %s" %
              (feature, ", ".join(names)))
    for lab, names in left_out.items():
        if names:
            print("syncarm test: opt-in label '%s' not run (%d: %s); run it with "
                  "toolchain/syncarm test -L %s" % (lab, len(names), ", ".join(names), lab))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"labels": rows, "not_run_cpu": needs}, f, indent=1)
    if silent:
        print("syncarm test: FAILED: skipped outside the opt-in labels: " + ", ".join(silent))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
