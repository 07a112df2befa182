#!/usr/bin/python3
"""Per-label summary of one ctest run, printed after ctest's own.

usage: test_summary.py BUILD_DIR JUNIT_XML OPT_IN_LABEL...

Reads the registered tests and their labels (ctest --show-only=json-v1) and
the results (ctest --output-junit). Prints, per label, the tests registered,
passed, failed, skipped and not run; then the opt-in labels left out. Exits 1
when a test outside the opt-in labels was skipped or not run: a test that
cannot run must say so by failing, never by skipping in silence.
"""
import json
import subprocess
import sys
import xml.etree.ElementTree as ET


def registered(build_dir):
    out = subprocess.run(["ctest", "--test-dir", build_dir, "--show-only=json-v1"],
                         check=True, capture_output=True, text=True).stdout
    labels = {}
    for t in json.loads(out)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        labels[t["name"]] = props.get("LABELS", ["(none)"])
    return labels


def results(junit):
    status = {}
    for case in ET.parse(junit).getroot().iter("testcase"):
        if case.find("failure") is not None or case.get("status") == "fail":
            status[case.get("name")] = "failed"
        elif case.find("skipped") is not None or case.get("status") in ("notrun", "disabled"):
            status[case.get("name")] = "skipped"
        else:
            status[case.get("name")] = "passed"
    return status


def main():
    build_dir, junit, opt_in = sys.argv[1], sys.argv[2], set(sys.argv[3:])
    labels, status = registered(build_dir), results(junit)
    rows = {}
    for name, labs in labels.items():
        for lab in labs:
            row = rows.setdefault(lab, {"tests": 0, "passed": 0, "failed": 0, "skipped": 0,
                                        "not run": 0})
            row["tests"] += 1
            row[status.get(name, "not run")] += 1
    cols = ["tests", "passed", "failed", "skipped", "not run"]
    print("\nsyncarm test: tests per label")
    print("  %-10s" % "label" + "".join("%9s" % c for c in cols))
    for lab in sorted(rows):
        note = "   (opt-in)" if lab in opt_in else ""
        print("  %-10s" % lab + "".join("%9d" % rows[lab][c] for c in cols) + note)
    silent = sorted(n for n, labs in labels.items()
                    if status.get(n, "not run") in ("skipped",) and not set(labs) & opt_in)
    counts = {s: sum(1 for v in status.values() if v == s) for s in ("passed", "failed", "skipped")}
    left_out = {lab: [n for n, labs in labels.items() if lab in labs and n not in status]
                for lab in sorted(opt_in)}
    print("syncarm test: %d run: %d passed, %d failed, %d skipped" %
          (len(status), counts["passed"], counts["failed"], counts["skipped"]))
    for lab, names in left_out.items():
        if names:
            print("syncarm test: opt-in label '%s' not run (%d: %s); run it with "
                  "toolchain/syncarm test -L %s" % (lab, len(names), ", ".join(names), lab))
    if silent:
        print("syncarm test: FAILED: skipped outside the opt-in labels: " + ", ".join(silent))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
