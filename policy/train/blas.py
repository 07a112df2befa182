"""Which BLAS torch runs on, and the trainer's refusal of the slow one.

Debian's torch takes libblas.so.3 from the alternatives system. Without an
optimized one installed it gets the reference BLAS (libblas3), and a PPO
update at minibatch 128 takes 94 ms instead of 8.5 ms (shared/notes/
pytorch.md). The libraries mapped into this process say which one it is.
"""
import os
import re

FAST = ("openblas", "blis", "mkl")
PACKAGE = "libopenblas0-pthread"


def mapped_blas(maps_text):
    """The BLAS libraries among a /proc/<pid>/maps text, sorted."""
    paths = {line.split()[-1] for line in maps_text.splitlines() if "/" in line}
    return sorted(p for p in paths if re.search(r"blas|blis|mkl", os.path.basename(p)))


def require_fast_blas(maps_text=None):
    """The loaded BLAS paths; raises SystemExit naming the package if none is fast."""
    if maps_text is None:
        import torch  # noqa: F401  (its BLAS is mapped once it is imported)
        with open("/proc/self/maps") as f:
            maps_text = f.read()
    libs = mapped_blas(maps_text)
    if not any(k in p for p in libs for k in FAST):
        raise SystemExit("ppo: torch runs on the reference BLAS (%s), 11x slower: install %s "
                         "(toolchain/bootstrap --python)" % (", ".join(libs) or "none found", PACKAGE))
    return libs


if __name__ == "__main__":
    print("\n".join(require_fast_blas()))
