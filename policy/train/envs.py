"""Process set-up shared by the ground tools (docs: ../../shared notes on torch).

Import this before torch: it pins BLAS to one thread and sets glibc malloc
so the updates do not page-fault (measured: 2x throughput), then finds the
syncarm_env module in a build folder.
"""

import ctypes
import glob
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIO = os.path.join(ROOT, "sim", "models", "scenario.json")

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")


def _mallopt():
    # M_TRIM_THRESHOLD -1, M_TOP_PAD -2, M_MMAP_THRESHOLD -3 (glibc malloc.h)
    try:
        libc = ctypes.CDLL("libc.so.6")
        libc.mallopt(-3, 64 << 20)
        libc.mallopt(-1, 1 << 30)
        libc.mallopt(-2, 64 << 20)
    except OSError:
        pass


_mallopt()


def import_env(build_dir=None):
    """Imports syncarm_env from BUILD/python (default: $SYNCARM_BUILD, else
    the newest build/*/python that has it)."""
    cands = []
    if build_dir:
        cands.append(os.path.join(os.path.abspath(build_dir), "python"))
    elif os.environ.get("SYNCARM_BUILD"):
        cands.append(os.path.join(os.environ["SYNCARM_BUILD"], "python"))
    else:
        found = glob.glob(os.path.join(ROOT, "build", "*", "python", "syncarm_env*.so"))
        found.sort(key=os.path.getmtime, reverse=True)
        cands += [os.path.dirname(f) for f in found]
    for c in cands:
        if glob.glob(os.path.join(c, "syncarm_env*.so")):
            sys.path.insert(0, c)
            import syncarm_env  # noqa: E402

            return syncarm_env
    raise SystemExit("syncarm_env not found (build target syncarm_env, or pass --build-dir)")
