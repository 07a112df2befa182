#!/bin/bash
# DLS baseline campaigns (issue 3), code at commit f9f9d1b.
cd /work/main
for c in nominal spin-error mismatch large-target; do
  echo "=== $c start $(date -u)"
  build/h3/bin/syncarm-mc --guidance dls --campaign $c --episodes 500 --seed 1 --jobs 1 --series 500 --series-stride 10 --out out/h3/dls-$c 2>&1 | tr '\r' '\n' | grep -v '^\[' 
  echo "=== $c end $(date -u)"
done
