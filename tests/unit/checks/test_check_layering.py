#!/usr/bin/env python3
"""The layering checker catches what it must: a copy of this repo's fsw/
with `#include "sim/plant/plant.hpp"` planted into one file (and, in a
second copy, an angled include of a library fsw/ may not use, and a
relative include that climbs out of fsw/) makes it exit 1 naming that
file:line, where the unplanted copy did not name it. The checker's own
rules (relative includes, generated IDL headers, the one tinyxml2
exception) are pinned with small trees."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CHECK = os.path.join(ROOT, "toolchain", "checks", "check_layering.py")
PLANT_INTO = "fsw/gnc/controller.cpp"


def run(fsw_dir):
    r = subprocess.run([sys.executable, CHECK, fsw_dir], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def copy_fsw():
    d = tempfile.mkdtemp(prefix="syncarm_layering_")
    shutil.copytree(os.path.join(ROOT, "fsw"), os.path.join(d, "fsw"), symlinks=True)
    return d


def plant(root, rel, text):
    """Inserts `text` as line 2 of root/rel; returns that line number."""
    path = os.path.join(root, rel)
    with open(path) as f:
        lines = f.readlines()
    lines.insert(1, text + "\n")
    with open(path, "w") as f:
        f.writelines(lines)
    return 2


class PlantedViolation(unittest.TestCase):
    def test_a_sim_include_in_a_copy_of_fsw_is_named_with_file_and_line(self):
        d = copy_fsw()
        try:
            _, before = run(os.path.join(d, "fsw"))
            line = plant(d, PLANT_INTO, '#include "sim/plant/plant.hpp"')
            rc, out = run(os.path.join(d, "fsw"))
            print(out, end="")
            where = f"{PLANT_INTO}:{line}:"
            self.assertEqual(rc, 1, out)
            self.assertIn(f'{where} #include "sim/plant/plant.hpp" is outside fsw/', out)
            self.assertNotIn(where, before)
        finally:
            shutil.rmtree(d)

    def test_a_foreign_library_and_a_climbing_relative_include_are_named(self):
        d = copy_fsw()
        try:
            a = plant(d, "fsw/nn/mlp.cpp", "#include <nlohmann/json.hpp>")
            b = plant(d, "fsw/exec/executive.cpp", '#include "../../hil/canopen/node.hpp"')
            c = plant(d, "fsw/io/topics.cpp", "#include <gtest/gtest.h>")
            rc, out = run(os.path.join(d, "fsw"))
            self.assertEqual(rc, 1, out)
            self.assertIn(f"fsw/nn/mlp.cpp:{a}: #include <nlohmann/json.hpp>", out)
            self.assertIn(f'fsw/exec/executive.cpp:{b}: #include "../../hil/canopen/node.hpp"', out)
            self.assertIn(f"fsw/io/topics.cpp:{c}: #include <gtest/gtest.h>", out)
        finally:
            shutil.rmtree(d)


class Rules(unittest.TestCase):
    def tree(self, files):
        d = tempfile.mkdtemp(prefix="syncarm_layering_rules_")
        for rel, text in files.items():
            os.makedirs(os.path.join(d, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(d, rel), "w") as f:
                f.write(text)
        self.addCleanup(shutil.rmtree, d)
        return os.path.join(d, "fsw")

    def test_what_fsw_may_include(self):
        fsw = self.tree({
            "fsw/a/x.hpp": "#pragma once\n",
            "fsw/a/x.cpp": ('#include "x.hpp"\n#include "fsw/a/x.hpp"\n#include "../a/x.hpp"\n'
                            "#include <vector>\n#include <cstdint>\n#include <sys/socket.h>\n"
                            "#include <linux/can.h>\n#include <Eigen/Core>\n#include <sodium.h>\n"
                            '#include <dds/dds.h>\n#include "msgs.h"\n'),
            "fsw/a/idl/msgs.idl": "module m { struct S { long x; }; };\n",
        })
        rc, out = run(fsw)
        self.assertEqual(rc, 0, out)

    def test_what_it_may_not(self):
        fsw = self.tree({
            "fsw/a/x.cpp": ('#include "tests/support/alloc_counter.hpp"\n#include "fsw/../sim/y.hpp"\n'
                            "#include <tinyxml2.h>\n#include HEADER\n  #  include <CLI/CLI.hpp>\n"),
        })
        rc, out = run(fsw)
        self.assertEqual(rc, 1, out)
        for n in range(1, 6):
            self.assertIn(f"fsw/a/x.cpp:{n}:", out)

    def test_tinyxml2_only_in_the_urdf_loader(self):
        fsw = self.tree({"fsw/model/urdf_loader.cpp": "#include <tinyxml2.h>\n"})
        self.assertEqual(run(fsw)[0], 0)

    def test_refuses_a_folder_that_is_not_fsw(self):
        self.assertEqual(run(os.path.join(ROOT, "sim"))[0], 2)


if __name__ == "__main__":
    unittest.main()
