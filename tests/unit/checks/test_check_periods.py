#!/usr/bin/env python3
"""The one-period guard (toolchain/checks/check_periods.py) catches the agent
step computed or written again: planted in a copy of the real tree it fails,
the clean copy and the real tree pass; each pattern is caught on a small
planted tree, and what is not a period (a tick's time, a progress bar of 30
characters, an alpha of 0.3, comments, strings, tests' reference values)
passes."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CHECK = os.path.join(ROOT, "toolchain", "checks", "check_periods.py")
FOLDERS = ("fsw", "sim", "hil", "toolchain", "policy", "tests")
SOURCES = (".cpp", ".hpp", ".h", ".cc", ".py")


def run(root):
    r = subprocess.run([sys.executable, CHECK, root], capture_output=True, text=True)
    return r.returncode, r.stdout


def copy_tree():
    """The sources the check reads, copied into a temporary folder."""
    d = tempfile.mkdtemp(prefix="syncarm_periods_copy_")
    for folder in FOLDERS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(ROOT, folder)):
            dirnames[:] = [x for x in dirnames if x not in ("node_modules", "__pycache__")]
            for name in filenames:
                if name.endswith(SOURCES):
                    src = os.path.join(dirpath, name)
                    dst = os.path.join(d, os.path.relpath(src, ROOT))
                    os.makedirs(os.path.dirname(dst), exist_ok=True)
                    shutil.copyfile(src, dst)
    return d


def append(root, rel, text):
    with open(os.path.join(root, rel), "a") as f:
        f.write(text)
    with open(os.path.join(root, rel)) as f:
        return f.read().count("\n")  # the planted line's number (text is one line)


class CopyOfTheTree(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.clean = copy_tree()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.clean)

    def planted(self, rel, text):
        d = tempfile.mkdtemp(prefix="syncarm_periods_planted_")
        shutil.rmtree(d)
        shutil.copytree(self.clean, d)
        self.addCleanup(shutil.rmtree, d)
        where = f"{rel}:{append(d, rel, text)}:"
        return run(d), where

    def test_the_clean_copy_passes(self):
        rc, out = run(self.clean)
        self.assertEqual(rc, 0, out)

    def test_a_duplicate_product_in_the_runner_fails(self):
        (rc, out), where = self.planted(
            "sim/mc/episode.cpp",
            "double stepS(const EpisodeConfig& c) { return c.controlPeriod * c.ticksPerStep; }\n")
        self.assertEqual(rc, 1, out)
        self.assertIn(where, out)

    def test_a_literal_period_in_a_plot_fails(self):
        (rc, out), where = self.planted("policy/plots/plot_mc.py", "width = 0.3 * max(1, k)\n")
        self.assertEqual(rc, 1, out)
        self.assertIn(where, out)


class PlantedPatterns(unittest.TestCase):
    def tree(self, files):
        d = tempfile.mkdtemp(prefix="syncarm_periods_")
        self.addCleanup(shutil.rmtree, d)
        for rel, text in {"fsw/ok.cpp": "int x;\n", **files}.items():
            os.makedirs(os.path.join(d, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(d, rel), "w") as f:
                f.write(text)
        return d

    def assert_each_reported(self, files):
        rc, out = run(self.tree(files))
        self.assertEqual(rc, 1, out)
        for rel in files:
            self.assertIn(f"{rel}:2:", out)

    def test_cxx_products_in_every_order_and_folder(self):
        codes = ("double p = c.controlPeriod * c.ticksPerStep;",
                 "return hold / (ec.ticksPerStep * ec.controlPeriod);",
                 "const double s = exec::kMinorFrameS * static_cast<double>(g.divisor);",
                 "double t = static_cast<double>(m->ticksPerStep) * m->controlPeriod * n;",
                 "double p = m_config->controlPeriod\n      * m_config->ticksPerStep;",
                 "double t = static_cast<double>(n) * cfg.controlPeriod * cfg.ticksPerStep;",
                 "double g = static_cast<double>(exec::kGuidancePeriodTicks) * exec::kMinorFrameS;")
        folders = ("sim/mc", "toolchain/cli/mc", "fsw/gnc", "tests/unit/sim", "hil/can", "sim/python",
                   "policy/export")
        self.assert_each_reported({f"{d}/p{i}.cpp": f"void f() {{\n  {c}\n}}\n"
                                   for i, (d, c) in enumerate(zip(folders, codes))})

    def test_cxx_literals_outside_tests(self):
        codes = ("const double simS = r.steps * 0.3;", "double t = s.tick * 0.01;",
                 "double total = s.total_steps * 30.0;", "int ticks = steps * 30;",
                 "double n = t / 0.01;", "double controlPeriod = 0.01;", "std::int64_t ticksPerStep = 30;",
                 "double a = 0.3 * k;")
        self.assert_each_reported({f"toolchain/cli/l{i}.cpp": f"struct S {{\n  {c}\n}};\n"
                                   for i, c in enumerate(codes)})

    def test_python_literals_and_products(self):
        codes = ("width = 0.3 * max(1, k)", "bins = np.floor(lo / 0.3)", "t = n * 30 * dt",
                 "dt = 0.01", "plot(agent_step=0.3)", "step = se.CONTROL_PERIOD_S * se.TICKS_PER_STEP",
                 "s = ticks_per_step * control_period", "x = steps * 0.01", "period = 30")
        self.assert_each_reported({f"policy/train/p{i}.py": f"import numpy as np\n{c}\n"
                                   for i, c in enumerate(codes)})

    def test_what_is_not_a_period_passes(self):
        cxx = ("// c.controlPeriod * c.ticksPerStep and r.steps * 0.3 in a comment\n"
               "/* total * 0.01\n   ticksPerStep = 30 */\n"
               "const char* s = \"x * 0.3\";\n"
               "double a = static_cast<double>(m_steps * m_c.ticksPerStep) * m_c.controlPeriod;\n"
               "double b = static_cast<double>(m_length[k] * m_config->ticksPerStep) * m_config->controlPeriod;\n"
               "double c = exec::periodS(c.ticksPerStep, c.controlPeriod) + t.episode_tick * exec::kMinorFrameS;\n"
               "double d = r.steps * exec::kAgentStepS + 0.35 * x + 1.01 * y + 300.0 * z + 0.3e-3 * w;\n"
               "std::int64_t e = 10'000 * 30'000;\n"
               "int f = run.stepsPerEpisode * run.ticksPerStep;\n")
        py = ('"""Bins on the 0.3 s grid: width = 0.3 * k."""\n'
              "# dt = 0.01\n"
              "ax.grid(alpha=0.3)\n"
              'bar = "#" * int(30 * frac)\n'
              "last.weight.mul_(0.01)\n"
              "def actor(init_std=0.3):\n    return init_std\n"
              "HIST_BINS = 30\n"
              "libc.mallopt(-1, 1 << 30)\n"
              "p.wait(timeout=30)\n"
              "mse = 0.98 * mse + 0.02 * loss\n"
              "step = summary['agent_step_s'] * 2\n")
        rc, out = run(self.tree({"sim/mc/ok.cpp": cxx, "policy/plots/ok.py": py,
                                 "tests/unit/x/ok.cpp": "double x = 0.3 * kRadPerDeg + t * 0.01;\n",
                                 "fsw/exec/rate_group_table.hpp":
                                     "double p = kMinorFrameS * static_cast<double>(g.divisor);\n"}))
        self.assertEqual(rc, 0, out)

    def test_the_tree_passes(self):
        rc, out = run(ROOT)
        self.assertEqual(rc, 0, out)


if __name__ == "__main__":
    unittest.main()
