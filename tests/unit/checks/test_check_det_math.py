#!/usr/bin/env python3
"""The libm guard (toolchain/checks/check_det_math.py) catches what it must on
planted calls in a temporary tree, lets det:: calls, comments, strings,
members named like libm functions and fsw/core/det_math.* through, and the
real tree passes it."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CHECK = os.path.join(ROOT, "toolchain", "checks", "check_det_math.py")


def run(root):
    r = subprocess.run([sys.executable, CHECK, root], capture_output=True, text=True)
    return r.returncode, r.stdout


class PlantedCalls(unittest.TestCase):
    def tree(self, files):
        d = tempfile.mkdtemp(prefix="syncarm_det_math_")
        for rel, text in {"fsw/ok.cpp": "int x;\n", **files}.items():
            os.makedirs(os.path.join(d, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(d, rel), "w") as f:
                f.write(text)
        return d

    def test_each_function_with_and_without_std_is_reported(self):
        files, want = {}, []
        for fn in ("sin", "cos", "tan", "exp", "log", "atan", "atan2", "acos", "asin", "pow",
                   "hypot", "tanh", "exp2", "log2", "cbrt", "expm1", "log1p"):
            for i, call in enumerate((f"std::{fn}(x)", f"{fn}(x)", f"::{fn}f(x)", f"std:: {fn} (x)")):
                rel = f"sim/plant/{fn}_{i}.cpp"
                files[rel] = f"double f(double x) {{\n  return {call};\n}}\n"
                want.append(f"{rel}:2:")
        rc, out = run(self.tree(files))
        self.assertEqual(rc, 1, out)
        for w in want:
            self.assertIn(w, out)

    def test_eigen_angle_axis_and_friends_are_reported(self):
        codes = ("Eigen::AngleAxisd a(q, n);", "auto q = a.slerp(t, b);",
                 "double d = a.angularDistance(b);", "auto e = R.eulerAngles(2, 1, 0);")
        files = {f"fsw/gnc/g{i}.cpp": f"void f() {{\n  {c}\n}}\n" for i, c in enumerate(codes)}
        rc, out = run(self.tree(files))
        self.assertEqual(rc, 1, out)
        for rel in files:
            self.assertIn(f"{rel}:2:", out)

    def test_every_folder_is_looked_at(self):
        folders = ("fsw/model", "fsw/nn", "sim/scenario", "sim/mc", "sim/config", "sim/plant")
        files = {f"{d}/a.hpp": "inline double f(double x) { return std::exp(x); }\n" for d in folders}
        rc, out = run(self.tree(files))
        self.assertEqual(rc, 1, out)
        for rel in files:
            self.assertIn(f"{rel}:1:", out)

    def test_what_is_not_a_libm_call_passes(self):
        code = ("// std::sin(x) in a comment\n/* std::log(x)\n   atan2(y, x) */\n"
                "const char* s = \"std::cos(x)\";\n"
                "double a = det::sin(x) + syncarm::det::atan2(y, x) + det::log(w);\n"
                "double b = v.norm() + m.cosine(x) + obj.log(1) + mylog(x) + x.exp2_(1);\n"
                "int sincosCount(int n);\n")
        rc, out = run(self.tree({"fsw/gnc/ok.cpp": code,
                                 "fsw/core/det_math.cpp": "double f(double x) { return std::sin(x); }\n",
                                 "sim/dds/free.cpp": "double g(double x) { return std::sin(x); }\n"}))
        self.assertEqual(rc, 0, out)

    def test_the_tree_passes(self):
        rc, out = run(ROOT)
        self.assertEqual(rc, 0, out)


if __name__ == "__main__":
    unittest.main()
