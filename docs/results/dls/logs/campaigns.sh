#!/bin/bash
# DLS baseline campaigns under the flight timing rule (guidance LET deadline
# D = 1, issue 13), re-run on 2026-12-25 at main a36c44b after issue 16's
# deterministic maths, with syncarm-mc copied out of the build tree so later
# builds could not change it mid-run. Then the figures and tables:
#   policy/plots/plot_mc.py OUT/dls-C [OUT/dls-nominal] --out docs/results/dls/C --table
set -euo pipefail
mc=${1:?usage: campaigns.sh SYNCARM_MC OUT}; out=${2:?usage}
for c in nominal spin-error mismatch large-target; do
  echo "=== $c start $(date -u)"
  "$mc" --guidance dls --campaign $c --episodes 500 --seed 1 --jobs 2 \
      --series 500 --series-stride 10 --out "$out/dls-$c" 2>&1 | tr '\r' '\n' | grep -v '^\['
  echo "=== $c end $(date -u)"
done
