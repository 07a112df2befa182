#!/usr/bin/env python3
"""The configure-time link rule (toolchain/checks/layering.cmake) catches what
it must: in a tiny project, an fsw target linking a sim target, a raw
library, an imported target, or another target's exception fails the
configure with each named; the allowed links configure.

    test_layering_links.py CMAKE"""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
PROJECT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "layering_links")
MODULE = os.path.join(ROOT, "toolchain", "checks", "layering.cmake")
CMAKE = sys.argv.pop(1) if len(sys.argv) > 1 else "cmake"


def configure(case):
    with tempfile.TemporaryDirectory(prefix="syncarm_links_") as b:
        r = subprocess.run([CMAKE, "-S", PROJECT, "-B", b, f"-DCASE={case}",
                            f"-DLAYERING_MODULE={MODULE}"], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


class LinkRule(unittest.TestCase):
    def test_allowed_links_configure(self):
        rc, out = configure("good")
        self.assertEqual(rc, 0, out)

    def test_each_bad_link_is_named(self):
        rc, out = configure("bad")
        print(out, end="")
        self.assertNotEqual(rc, 0, out)
        flat = " ".join(out.split())
        self.assertIn("fsw layering: a flight target may link only fsw/ targets", flat)
        self.assertIn("fsw_app (fsw/) links sim_plant (defined in sim/)", flat)
        self.assertIn("fsw_app (fsw/) links ext_special (not a target of this project", flat)
        self.assertIn("fsw_app (fsw/) links m (not a target of this project", flat)
        self.assertIn("fsw_core (fsw/) links ext_imported (imported, not in the allowed list)", flat)
        self.assertNotIn("fsw_model (fsw/) links", flat)


if __name__ == "__main__":
    unittest.main()
