#!/usr/bin/env python3
"""No libm transcendental on the trajectory paths (issue 16, STYLE 7c): the
C++ sources under fsw/, sim/plant, sim/scenario, sim/mc and sim/config call
syncarm::det (fsw/core/det_math.hpp), never libm's sin, cos, tan, exp, log,
atan, atan2, acos, asin, pow, hypot, tanh, exp2, log2, cbrt, expm1, log1p
(with or without std::, their f/l forms too) nor Eigen's AngleAxis, slerp,
angularDistance or eulerAngles (which call them).

    toolchain/checks/check_det_math.py [ROOT]     (default: this repo)

Exempt: fsw/core/det_math.* (the implementation). Calls written det::name(
or syncarm::det::name( are ours. Comments and string literals do not count.
Prints every violation as PATH:LINE: text and exits 1 when there is one, 0
when there is none, 2 for a bad argument.
"""
import re
import sys

from tree_check import run, source_files, strip_comments_and_strings

FOLDERS = ("fsw", "sim/plant", "sim/scenario", "sim/mc", "sim/config")
EXEMPT_PREFIXES = ("fsw/core/det_math",)
SOURCES = (".cpp", ".hpp", ".h", ".cc", ".hh", ".ipp", ".inl")
FUNCTIONS = ("sin cos tan exp log atan atan2 acos asin pow hypot tanh exp2 log2 cbrt "
             "expm1 log1p").split()
# name( or name<f|l>( not preceded by an identifier character, '.', or '::'
# unless that '::' is std::; det:: calls are ours.
CALL = re.compile(r"(?<![\w.])((?:::)?(?:std\s*::\s*)?)((?:%s)[fl]?)\s*\(" % "|".join(FUNCTIONS))
EIGEN = re.compile(r"\bAngleAxis\w*|\.\s*slerp\s*\(|\bangularDistance\s*\(|\beulerAngles\s*\(")


def violations(root):
    found = []
    for rel, path in source_files(root, FOLDERS, SOURCES):
        if rel.startswith(EXEMPT_PREFIXES):
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            raw = f.read()
        lines = raw.splitlines()
        code = strip_comments_and_strings(raw).splitlines()
        for no, line in enumerate(code, 1):
            hits = [m.group(0) for m in CALL.finditer(line)
                    if not line[:m.start()].rstrip().endswith("det::")]
            hits += [m.group(0) for m in EIGEN.finditer(line)]
            if hits:
                found.append(f"{rel}:{no}: {', '.join(hits)}: {lines[no - 1].strip()}")
    return found


def main(argv):
    return run(argv, __doc__, violations,
               lambda n: f"{n} libm/AngleAxis call(s) on the trajectory paths: use syncarm::det "
                         "(fsw/core/det_math.hpp) or fsw/model/rotation.hpp",
               "no libm transcendental or Eigen AngleAxis on the trajectory paths")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
