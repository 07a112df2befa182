#!/usr/bin/env python3
"""The sim/ dependency check catches what it must: in a copy of this repo's
sim/, an include of a flight-app header planted into one file makes it exit 1
naming that file:line; the tree as it is passes, and includes of the flight
maths (fsw/gnc, fsw/nn) are allowed."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CHECK = os.path.join(ROOT, "toolchain", "checks", "check_sim_deps.py")
PLANT_INTO = "sim/mc/episode.cpp"


def run(sim_dir):
    r = subprocess.run([sys.executable, CHECK, sim_dir], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


class SimDeps(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="syncarm_sim_deps_")
        shutil.copytree(os.path.join(ROOT, "sim"), os.path.join(self.dir, "sim"), symlinks=True)
        self.sim = os.path.join(self.dir, "sim")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def plant(self, text):
        path = os.path.join(self.dir, PLANT_INTO)
        with open(path) as f:
            lines = f.readlines()
        lines.insert(1, text + "\n")
        with open(path, "w") as f:
            f.writelines(lines)

    def test_the_tree_passes(self):
        rc, out = run(self.sim)
        self.assertEqual(rc, 0, out)
        self.assertRegex(out, r"check_sim_deps: [1-9]\d* files under sim/, 0 violation")

    def test_a_planted_flight_app_include_is_named_with_file_and_line(self):
        self.plant('#include "fsw/app/guidance_task.hpp"')
        rc, out = run(self.sim)
        self.assertEqual(rc, 1, out)
        self.assertIn(f'{PLANT_INTO}:2: #include "fsw/app/guidance_task.hpp"', out)

    def test_the_flight_maths_are_allowed(self):
        self.plant('#include "fsw/gnc/closed_loop.hpp"\n#include "fsw/nn/mlp.hpp"')
        rc, out = run(self.sim)
        self.assertEqual(rc, 0, out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
