#!/usr/bin/env bash
# Monte Carlo evaluation of a policy image with the flight engine (issue 6):
# `syncarm mc --guidance policy` per campaign, then the paper-figure plots.
#   policy/eval/run_eval.sh IMAGE OUT_DIR EPISODES JOBS CAMPAIGN [CAMPAIGN...]
# Writes OUT_DIR/<campaign>/{episodes.csv,series.csv,summary.json} and
# OUT_DIR/<campaign>/plots/*.png. Seed 1: the same scenarios as the DLS
# baseline of docs/results/dls (episode i of seed 1 in every campaign).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
img=${1:?usage}; out=${2:?usage}; n=${3:?usage}; jobs=${4:?usage}; shift 4
build=${SYNCARM_BUILD:-$root/build/default}
for c in "$@"; do
  "$build/bin/syncarm-mc" --guidance policy --image "$img" --public "$root/tests/data/keys/policy_test.pub" \
    --campaign "$c" --episodes "$n" --seed 1 --jobs "$jobs" --series "$n" --series-stride 10 --out "$out/$c"
  /usr/bin/python3 "$root/policy/plots/plot_mc.py" "$out/$c" --out "$out/$c/plots"
done
