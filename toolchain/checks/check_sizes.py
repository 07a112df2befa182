#!/usr/bin/env python3
"""Size limits of the project's sources (issue 13): no source file over 400
lines, no function over 60 lines (C++: body from its opening to its closing
brace, lambdas counted in their function; Python: def to its last line).

    toolchain/checks/check_sizes.py [ROOT] [--max-file N] [--max-function N]

Prints every violation as PATH:LINE and exits 1 when there is one. Generated
and third-party files are not ours and not looked at (build/, .git/).
"""
import argparse
import ast
import os
import re
import sys

FOLDERS = ("fsw", "sim", "hil", "policy", "toolchain", "tests")
CPP = (".cpp", ".hpp", ".h", ".cc")
PY = (".py",)
SHELL = (".sh",)


def strip_cpp(text):
    """Comments, string and char literals blanked; newlines kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


FUNC_TAIL = re.compile(
    r"\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>,\s*&]+|\s)*$")
LAMBDA_TAIL = re.compile(r"\]\s*(\([^)]*\))?\s*(mutable|noexcept|->\s*[\w:<>,\s*&]+|\s)*$")


def cpp_functions(text):
    """(first line, line count) of every function body at namespace or class scope."""
    s = strip_cpp(text)
    stack, found, last = [], [], 0
    for i, c in enumerate(s):
        if c in ";{}":
            head = s[last:i].strip()
            if c == "{":
                in_function = any(k == "f" for k, _ in stack)
                if in_function:
                    kind = "b"
                elif re.search(r"\b(namespace|extern)\b", head):
                    kind = "n"
                elif re.search(r"\b(class|struct|enum|union)\b", head) and "(" not in head:
                    kind = "c"
                elif FUNC_TAIL.search(head) or LAMBDA_TAIL.search(head) or re.search(
                        r"\)\s*:\s*[\w:]+\s*[({]", head) or re.match(r"^\w+\s*\(.*\)\s*$", head):
                    kind = "f"
                elif re.search(r":\s*[\w:]+[({].*$", head) and "(" in head:
                    kind = "f"  # constructor with an initializer list
                else:
                    kind = "b"
                stack.append((kind, i))
            elif c == "}" and stack:
                kind, start = stack.pop()
                if kind == "f" and not any(k == "f" for k, _ in stack):
                    first = s.count("\n", 0, start) + 1
                    found.append((first, s.count("\n", start, i) + 1))
            last = i + 1
    return found


def py_functions(text):
    try:
        tree = ast.parse(text)
    except SyntaxError:
        return []
    return [(n.lineno, n.end_lineno - n.lineno + 1) for n in ast.walk(tree)
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def sources(root):
    for top in FOLDERS:
        for d, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = sorted(x for x in dirs if x not in ("build", ".git", "__pycache__"))
            for f in sorted(files):
                if f.endswith(CPP + PY + SHELL):
                    yield os.path.join(d, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    ap.add_argument("--max-file", type=int, default=400)
    ap.add_argument("--max-function", type=int, default=60)
    a = ap.parse_args()
    root = os.path.normpath(a.root)
    bad = 0
    for path in sources(root):
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        lines = text.count("\n") + (0 if text.endswith("\n") else 1)
        if lines > a.max_file:
            print(f"{rel}:1: file has {lines} lines (limit {a.max_file})")
            bad += 1
        funcs = cpp_functions(text) if path.endswith(CPP) else (
            py_functions(text) if path.endswith(PY) else [])
        for first, count in funcs:
            if count > a.max_function:
                print(f"{rel}:{first}: function has {count} lines (limit {a.max_function})")
                bad += 1
    print(f"check_sizes: {bad} violation(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
