"""What the source-tree checks share (check_det_math.py, check_periods.py):
C++ text with its comments and literals blanked, the files of some folders,
and the command line `CHECK [ROOT]` with its exit codes (0 clean, 1 a
violation, 2 a bad argument)."""
import os
import re
import sys

SKIP_DIRS = {"node_modules", "__pycache__", ".git"}


def strip_comments_and_strings(text):
    """C++ comments, string and char literals blanked; newlines kept."""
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
        elif text[i] in "\"'" and not (text[i] == "'" and i > 0 and text[i - 1].isalnum()):
            q, j = text[i], i + 1  # (a ' after a digit is a digit separator: 10'000)
            while j < n and text[j] != q and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def source_files(root, folders, exts):
    """(path relative to root with '/', path) of the files ending in `exts`
    under each of `folders`, in a stable order."""
    for folder in folders:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
            dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS)
            for name in sorted(filenames):
                if name.endswith(exts):
                    path = os.path.join(dirpath, name)
                    yield os.path.relpath(path, root).replace(os.sep, "/"), path


def run(argv, doc, violations, failed, clean):
    """The check's main: ROOT (default: this repo), its violations printed,
    then `failed(count)` on stderr or `clean` on stdout. The exit code."""
    if len(argv) > 2 or (len(argv) == 2 and not os.path.isdir(argv[1])):
        print(doc, file=sys.stderr)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    root = argv[1] if len(argv) == 2 else os.path.dirname(os.path.dirname(here))
    if not os.path.isdir(os.path.join(root, "fsw")):
        print(f"{root}: no fsw/ folder", file=sys.stderr)
        return 2
    found = violations(root)
    for v in found:
        print(v)
    if found:
        print(failed(len(found)), file=sys.stderr)
        return 1
    print(clean)
    return 0
