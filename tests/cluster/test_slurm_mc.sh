#!/bin/bash
# A campaign through a real single-node Slurm (issue 17): starts
# toolchain/cluster/local-slurm, runs the same small DLS campaign as an srun
# MPI job (2 ranks) and as a job array (3 shards) plus merge, and checks that
# both give episodes.csv, series.csv, replay.csv and summary.json byte-identical to
# `syncarm-mc --jobs 1` run directly. Fails (never skips) when a package or
# daemon is missing. Usage: test_slurm_mc.sh SYNCARM_MC SOURCE_DIR WORK_DIR
set -euo pipefail
mc=$(realpath "$1")
src=$(realpath "$2")
work=$3
cluster=$src/toolchain/cluster

fail() { echo "test_slurm_mc: FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
# The state folder holds unix sockets (munge, slurmstepd): a short path under
# /tmp keeps them under the 108-byte limit whatever the build folder's depth.
state=$(mktemp -d /tmp/syncarm-slurm.XXXXXX)
stop_cluster() {
  "$cluster/local-slurm" stop --state "$state" || true
  rm -rf "$state"
}
trap stop_cluster EXIT

# A test copy of the scenario with 50 s episodes instead of 420 s: short,
# and 1 of the 6 episodes succeeds, so both outcomes are compared. The
# flight table keeps its place (absolute path).
/usr/bin/python3 - "$src/sim/models/scenario.json" "$work/scenario.json" <<'EOF'
import json, os, sys
cfg = json.load(open(sys.argv[1]))
cfg["flight_config"] = os.path.normpath(os.path.join(os.path.dirname(sys.argv[1]), cfg["flight_config"]))
cfg["scenario"]["episode_s"] = 50.0
json.dump(cfg, open(sys.argv[2], "w"), indent=1)
EOF
campaign=(--guidance dls --campaign nominal --episodes 6 --seed 17 --series 1
          --jobs 1 --config "$work/scenario.json")

echo "== reference: syncarm-mc --jobs 1"
"$mc" "${campaign[@]}" --out "$work/ref" > "$work/ref.log" || fail "reference run failed (log: $work/ref.log)"

echo "== start local Slurm in $state"
"$cluster/local-slurm" start --state "$state" --cpus 4 || fail "local Slurm did not come up"
export SLURM_CONF=$state/slurm.conf

echo "== srun MPI job, 2 ranks"
"$cluster/slurm-mc" --mc "$mc" --mode mpi --tasks 2 --wait --timeout 90 \
  -- "${campaign[@]}" --out "$work/mpi" || fail "MPI job failed"

echo "== job array, 3 shards + merge"
"$cluster/slurm-mc" --mc "$mc" --mode array --tasks 3 --wait --timeout 90 \
  -- "${campaign[@]}" --out "$work/array" || fail "job array failed"

for run in mpi array; do
  for f in episodes.csv series.csv replay.csv summary.json; do
    cmp "$work/ref/$f" "$work/$run/$f" || fail "$run/$f differs from the --jobs 1 run"
  done
done
# The identity must come from a real 2-rank run and real shards, not from
# independent single-process runs that happen to write the same files.
/usr/bin/python3 - "$work" <<'EOF' || fail "campaign hash, ranks or shards do not agree"
import glob, json, sys
w = sys.argv[1]
hashes = {r: json.load(open(f"{w}/{r}/summary.json"))["campaign_hash"] for r in ("ref", "mpi", "array")}
print("campaign_hash:", hashes)
assert len(set(hashes.values())) == 1, hashes
ranks = json.load(open(f"{w}/mpi/run.json")).get("ranks")
assert ranks == 2, f"mpi run.json says ranks={ranks}, want 2"
shards = sorted(glob.glob(f"{w}/array/journal/shard-*.bin"))
assert len(shards) == 3, f"want 3 shard journals, got {shards}"
EOF
echo "test_slurm_mc: PASS"
