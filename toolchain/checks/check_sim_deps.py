#!/usr/bin/env python3
"""The simulator builds on the flight maths, not on the flight app (issue 27):
no file under sim/ includes a header of fsw/app/ (the tasks, the topology, the
I/O loop). sim/ uses fsw/gnc (the closed-loop step, the guidance laws),
fsw/nn, fsw/model and fsw/exec's rate table; a ground tool that joins the
flight app and the plant (toolchain/cli/lockstep) lives outside sim/.

    toolchain/checks/check_sim_deps.py [SIM_DIR]     (default: this repo's sim/)

Prints every violation as PATH:LINE (PATH relative to SIM_DIR's parent) and
exits 1 when there is one; 0 when there is none; 2 for a bad argument.
"""
import os
import re
import sys

SOURCES = (".h", ".hpp", ".c", ".cc", ".cpp", ".cxx", ".inl", ".ipp")
FORBIDDEN = ("fsw/app/",)
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]*)[>"]')


def check(sim_dir):
    """All violations under sim_dir as 'PATH:LINE: message' lines, and the files read."""
    parent = os.path.dirname(sim_dir)
    report, files = [], 0
    for d, dirs, names in os.walk(sim_dir):
        dirs.sort()
        for name in sorted(n for n in names if n.endswith(SOURCES)):
            path = os.path.join(d, name)
            rel = os.path.relpath(path, parent).replace(os.sep, "/")
            files += 1
            with open(path, encoding="utf-8", errors="replace") as f:
                for n, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if m and os.path.normpath(m.group(1)).startswith(FORBIDDEN):
                        report.append(f'{rel}:{n}: #include "{m.group(1)}": sim/ may not use the '
                                      "flight app (fsw/app/)")
    return report, files


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "..", "sim"))
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        print("usage: check_sim_deps.py [SIM_DIR]", file=sys.stderr)
        return 2
    sim_dir = os.path.abspath(argv[1] if len(argv) == 2 else default).rstrip("/")
    if not os.path.isdir(sim_dir):
        print(f"check_sim_deps: {sim_dir} is not a folder", file=sys.stderr)
        return 2
    report, files = check(sim_dir)
    for line in report:
        print(line)
    print(f"check_sim_deps: {files} files under sim/, {len(report)} violation(s)")
    return 1 if report else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
