#!/bin/sh
# run_campaigns.sh OUT IMAGE EPISODES -- CMD...: the hash table's two
# campaigns (nominal, master seed 1, EPISODES episodes of 420 s; DLS and the
# policy IMAGE) run by CMD (syncarm-mc, or an emulator and syncarm-mc) into
# OUT/dls and OUT/policy. POSIX sh: it also runs inside the guest.
set -eu
out=$1 image=$2 episodes=$3
shift 3
[ "$1" = "--" ] || { echo "run_campaigns: expected --" >&2; exit 2; }
shift
mkdir -p "$out"
# --no-collision-truth: the truth only reads the plant (its hash is the same
# either way: tests/unit/sim/collision), the aarch64 build has none, and
# under emulation it would double the cost.
common="--campaign nominal --seed 1 --episodes $episodes --series 0 --jobs 2 --no-collision-truth"
# shellcheck disable=SC2086
"$@" --guidance dls $common --out "$out/dls" >"$out/dls.log" 2>&1 \
  || { cat "$out/dls.log" >&2; exit 1; }
# shellcheck disable=SC2086
"$@" --guidance policy --image "$image" $common --out "$out/policy" >"$out/policy.log" 2>&1 \
  || { cat "$out/policy.log" >&2; exit 1; }
