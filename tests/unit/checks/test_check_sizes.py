#!/usr/bin/env python3
"""The size checker catches what it must (planted violations) and the tree
passes it: a 61-line C++ function, a 61-line Python function and a 401-line
file are each reported with their path and line; 60 lines are not."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CHECK = os.path.join(ROOT, "toolchain", "checks", "check_sizes.py")


def run(root):
    r = subprocess.run([sys.executable, CHECK, root], capture_output=True, text=True)
    return r.returncode, r.stdout


def cpp_function(name, body_lines):
    body = "".join(f"  x += {i};  // {{ not a brace\n" for i in range(body_lines - 3))
    return f"int {name}(int x) {{\n{body}  return x;\n}}\n"


class PlantedViolations(unittest.TestCase):
    def tree(self, files):
        d = tempfile.mkdtemp(prefix="syncarm_sizes_")
        for rel, text in files.items():
            os.makedirs(os.path.join(d, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(d, rel), "w") as f:
                f.write(text)
        return d

    def test_long_cpp_function_is_reported_at_its_line(self):
        d = self.tree({"fsw/a.cpp": "#include <x>\n\n" + cpp_function("ok", 60) + cpp_function("big", 61)})
        rc, out = run(d)
        self.assertEqual(rc, 1, out)
        self.assertIn("fsw/a.cpp:63: function has 61 lines", out)
        self.assertNotIn("fsw/a.cpp:3:", out)

    def test_member_functions_constructors_and_lambdas(self):
        cls = ("namespace n {\nstruct S {\n  S() : a(1) {\n" + "    ++a;\n" * 60 + "  }\n  int a;\n};\n"
               "void f() {\n  auto g = [] {\n" + "    int y = 0; (void)y;\n" * 60 + "  };\n  g();\n}\n}\n")
        rc, out = run(self.tree({"sim/b.hpp": cls}))
        self.assertEqual(rc, 1, out)
        self.assertIn("sim/b.hpp:3: function has 62 lines", out)
        self.assertIn("sim/b.hpp:67: function has 65 lines", out)

    def test_long_python_function_and_long_file(self):
        py = "def f():\n" + "    x = 1\n" * 60 + "\n" + "y = 2\n" * 340
        rc, out = run(self.tree({"policy/c.py": py}))
        self.assertEqual(rc, 1, out)
        self.assertIn("policy/c.py:1: function has 61 lines", out)
        self.assertIn("policy/c.py:1: file has 402 lines", out)

    def test_limits_themselves_pass(self):
        rc, out = run(self.tree({"hil/d.cpp": cpp_function("ok", 60), "tests/e.py": "x = 1\n" * 400}))
        self.assertEqual(rc, 0, out)


class TheTree(unittest.TestCase):
    def test_repository_meets_the_limits(self):
        rc, out = run(ROOT)
        self.assertEqual(rc, 0, out)


if __name__ == "__main__":
    unittest.main()
