#!/usr/bin/env python3
"""The same bits on every CPU (issue 16): the state hash of each episode of
two campaigns (DLS and policy guidance; nominal, master seed 1, 420 s each)
from each build and CPU below must be identical. Writes the table as
Markdown to OUT/hash_table.md and stdout; exits 1 if any hash differs or a
row could not run (it never skips one)."""

import argparse
import concurrent.futures
import csv
import json
import pathlib
import subprocess
import sys
import time


def rows(root: pathlib.Path, build: pathlib.Path):
    """(name, command prefix running syncarm-mc) for each build and CPU."""
    default = build / "bin/syncarm-mc"
    return [
        ("x86-64, `-march=native` (build/native: every target for the CPU it was built on)",
         [str(root / "build/native/bin/syncarm-mc")]),
        (f"x86-64, `-march=x86-64` ({build.name})", [str(default)]),
        (f"{build.name} under `qemu-x86_64 -cpu Nehalem` (no FMA, no AVX)",
         ["qemu-x86_64", "-cpu", "Nehalem", str(default)]),
        ("aarch64 (build/aarch64) under `qemu-aarch64`",
         # -L /: the multiarch loader and libc6:arm64 (as the toolchain file's emulator)
         ["qemu-aarch64", "-L", "/", str(root / "build/aarch64/bin/syncarm-mc")]),
        (f"{build.name} in the QEMU system guest (`qemu-system-x86_64`, CPU qemu64)", None),
    ]


def run_row(root, build, here, out, image, episodes, prefix):
    """Runs the two campaigns; returns the folder holding dls/ and policy/."""
    if prefix is None:  # the guest: run_vcan.sh shares / read-only and OUT writable
        cmd = [str(root / "tests/sil/vcan/run_vcan.sh"), "--cache", str(root / "build/vcan"),
               "--out", str(out), "--timeout", "1500", "--",
               str(here / "guest_hash.sh"), str(build / "bin/syncarm-mc"),
               str(image), str(episodes)]
        out = out / "guest"
    else:
        if not pathlib.Path(prefix[-1]).exists():
            raise RuntimeError(f"{prefix[-1]} is missing (the cross.build fixtures build it)")
        cmd = [str(here / "run_campaigns.sh"), str(out), str(image), str(episodes), "--", *prefix]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"exit {done.returncode}: {' '.join(cmd)}\n{done.stdout[-3000:]}{done.stderr[-3000:]}")
    return out


def hashes(folder: pathlib.Path):
    """Per-episode state hashes and the campaign hash of one campaign folder."""
    with open(folder / "episodes.csv", newline="") as f:
        episodes = [row["hash"] for row in csv.DictReader(f)]
    summary = json.loads((folder / "summary.json").read_text())
    return episodes, summary["campaign_hash"]


def main():
    here = pathlib.Path(__file__).resolve().parent
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--root", type=pathlib.Path, default=here.parents[1])
    ap.add_argument("--build", type=pathlib.Path, default=here.parents[1] / "build/default",
                    help="the x86-64 (-march=x86-64) build tree")
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--episodes", type=int, default=3)
    args = ap.parse_args()
    root = args.root.resolve()
    image = root / "policy/images" / (root / "policy/images/DEFAULT").read_text().strip()
    args.out.mkdir(parents=True, exist_ok=True)

    build = args.build.resolve()

    def one(i, name, prefix):
        """(name, hashes or None, wall s, error or None) of row i."""
        start = time.monotonic()
        try:
            folder = run_row(root, build, here, (args.out / f"row{i}").resolve(), image, args.episodes, prefix)
            result, error = {g: hashes(folder / g) for g in ("dls", "policy")}, None
        except (RuntimeError, OSError, KeyError, ValueError) as e:
            result, error = None, f"{name}: {e}"
        print(f"hash_table: {name}: {'ran' if result else 'FAILED'} in {time.monotonic() - start:.0f} s",
              flush=True)
        return name, result, time.monotonic() - start, error

    # Two rows at a time (the host's two cores): the emulated rows dominate.
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        table = list(pool.map(lambda r: one(*r), [(i, n, p) for i, (n, p) in enumerate(rows(root, build))]))
    failures = [e for *_, e in table if e]
    table = [(n, r, w) for n, r, w, _ in table]

    ref = next((r for _, r, _ in table if r), None)
    head = "| build and CPU | " + " | ".join(
        [f"DLS ep {e}" for e in range(args.episodes)] + ["DLS campaign"]
        + [f"policy ep {e}" for e in range(args.episodes)] + ["policy campaign", "wall s", "same"]) + " |"
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for name, result, wall in table:
        if result is None:
            lines.append(f"| {name} | " + " | ".join(["—"] * (2 * args.episodes + 2)) + f" | {wall:.0f} | **did not run** |")
            continue
        cells = result["dls"][0] + [result["dls"][1]] + result["policy"][0] + [result["policy"][1]]
        same = result == ref
        if not same:
            failures.append(f"{name}: hashes differ from the first row")
        lines.append(f"| {name} | " + " | ".join(f"`{c}`" for c in cells) + f" | {wall:.0f} | {'yes' if same else '**NO**'} |")
    text = (f"State hashes, nominal campaign, master seed 1, {args.episodes} episodes of 420 s, "
            f"DLS and policy `{image.name}`:\n\n" + "\n".join(lines) + "\n")
    (args.out / "hash_table.md").write_text(text)
    print(text)
    for f in failures:
        print(f"hash_table: FAIL: {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
