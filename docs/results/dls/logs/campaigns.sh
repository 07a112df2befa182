#!/bin/bash
# DLS baseline campaigns under the flight timing rule, guidance LET deadline
# D = 1 (issue 13). syncarm-mc built at commit 3ceb586 (the runner's D = 1),
# copied out of the build tree so later builds could not change it mid-run;
# scenario.json of that commit (the gains and limits moved to
# fsw/config/flight.cfg right after, with the same values).
cd /work/main
for c in nominal spin-error mismatch large-target; do
  echo "=== $c start $(date -u)"
  /tmp/mc-d1/syncarm-mc --config /tmp/mc-d1/models/scenario.json --guidance dls --campaign $c \
      --episodes 500 --seed 1 --jobs 1 --series 500 --series-stride 10 --out /tmp/mc-d1/out/dls-$c 2>&1 |
    tr '\r' '\n' | grep -v '^\['
  echo "=== $c end $(date -u)"
done
# figures: policy/plots/plot_mc.py /tmp/mc-d1/out/dls-C [/tmp/mc-d1/out/dls-nominal] --out docs/results/dls/C --table
