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
import os
import re
import sys

FOLDERS = ("fsw", "sim/plant", "sim/scenario", "sim/mc", "sim/config")
EXEMPT_PREFIXES = ("fsw/core/det_math",)
SOURCES = (".cpp", ".hpp", ".h", ".cc", ".hh", ".ipp", ".inl")
FUNCTIONS = ("sin cos tan exp log atan atan2 acos asin pow hypot tanh exp2 log2 cbrt "
             "expm1 log1p").split()
# name( or name<f|l>( not preceded by an identifier character, '.', or '::'
# unless that '::' is std::; det:: calls are ours.
CALL = re.compile(r"(?<![\w.])((?:::)?(?:std\s*::\s*)?)((?:%s)[fl]?)\s*\(" % "|".join(FUNCTIONS))
EIGEN = re.compile(r"\bAngleAxis\w*|\.\s*slerp\s*\(|\bangularDistance\s*\(|\beulerAngles\s*\(")


def strip_comments_and_strings(text):
    """Comments, string and char literals blanked; newlines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text[i] in "\"'":
            q, j = text[i], i + 1
            while j < n and text[j] != q and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def violations(root):
    found = []
    for folder in FOLDERS:
        base = os.path.join(root, folder)
        for dirpath, dirnames, filenames in os.walk(base):
            dirnames.sort()
            for name in sorted(filenames):
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                if not name.endswith(SOURCES) or rel.startswith(EXEMPT_PREFIXES):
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
    if len(argv) > 2 or (len(argv) == 2 and not os.path.isdir(argv[1])):
        print(__doc__, file=sys.stderr)
        return 2
    root = argv[1] if len(argv) == 2 else os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    if not os.path.isdir(os.path.join(root, "fsw")):
        print(f"{root}: no fsw/ folder", file=sys.stderr)
        return 2
    found = violations(root)
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} libm/AngleAxis call(s) on the trajectory paths: use syncarm::det "
              "(fsw/core/det_math.hpp) or fsw/model/rotation.hpp", file=sys.stderr)
        return 1
    print("no libm transcendental or Eigen AngleAxis on the trajectory paths")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
