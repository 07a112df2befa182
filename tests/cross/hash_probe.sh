#!/bin/bash
# hash_probe.sh BUILD OUT: the hashes a behaviour-preserving change must keep
# (issue 27): for the campaigns nominal, mismatch and spin-error, with DLS
# and a fixed policy (policy/images/ppo-s1.img, not DEFAULT: shipping another
# policy must not move the probe), 4 episodes each at
# master seed 8675309, the campaign hash and every episode's state hash
# (syncarm-mc); and the lockstep run's trajectory hash, single-threaded and
# per group (syncarm-lockstep, 200 steps). Writes OUT/hashes.txt and prints
# it; diff two of them, e.g. from a worktree at the base commit:
#   tests/cross/hash_probe.sh build/default /tmp/after
#   diff /tmp/before/hashes.txt /tmp/after/hashes.txt
# Needs the targets syncarm-mc and syncarm-lockstep built in BUILD.
set -euo pipefail
b=$1 out=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
mkdir -p "$out"
img=$root/policy/images/ppo-s1.img
: >"$out/hashes.txt"
field() { /usr/bin/python3 - "$@" <<'PY'
import csv, json, sys
kind, path = sys.argv[1], sys.argv[2]
if kind == "campaign":
    print(json.load(open(path))["campaign_hash"])
else:
    print(" ".join(r["hash"] for r in csv.DictReader(open(path))))
PY
}
for c in nominal mismatch spin-error; do
  for g in dls policy; do
    extra=()
    [[ $g == policy ]] && extra=(--image "$img")
    "$b/bin/syncarm-mc" --guidance "$g" "${extra[@]}" --campaign "$c" --seed 8675309 \
      --episodes 4 --series 0 --jobs 2 --out "$out/$c-$g" >"$out/$c-$g.log" 2>&1
    echo "mc $c $g campaign $(field campaign "$out/$c-$g/summary.json")" \
         "episodes $(field episodes "$out/$c-$g/episodes.csv")" >>"$out/hashes.txt"
  done
done
for th in single per-group; do
  "$b/bin/syncarm-lockstep" --seed 8675309 --campaign nominal --threading "$th" --steps 200 \
    >"$out/lockstep-$th.log" 2>&1
  echo "lockstep $th $(grep -i 'trajectory hash' "$out/lockstep-$th.log")" >>"$out/hashes.txt"
done
cat "$out/hashes.txt"
