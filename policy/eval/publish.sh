#!/usr/bin/env bash
# Copies `syncarm mc` evaluation folders into docs/results/<name>/ in the layout
# of docs/results/dls: <campaign>_episodes.csv, <campaign>_summary.json,
# <campaign>/*.png (series.csv is not committed: rerun to get it).
#   policy/eval/publish.sh EVAL_DIR RESULTS_DIR CAMPAIGN [CAMPAIGN...]
set -euo pipefail
src=${1:?usage}; dst=${2:?usage}; shift 2
mkdir -p "$dst"
for c in "$@"; do
  cp "$src/$c/episodes.csv" "$dst/${c}_episodes.csv"
  cp "$src/$c/summary.json" "$dst/${c}_summary.json"
  if [ -d "$src/$c/plots" ]; then  # the gate re-runs have no series, so no plots
    mkdir -p "$dst/$c"
    cp "$src/$c/plots/"*.png "$dst/$c/"
  fi
done
