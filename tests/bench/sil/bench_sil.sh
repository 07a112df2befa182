#!/usr/bin/env bash
# SIL benchmark (issue 7; not a test): lockstep wall time against simulated
# time for full 420 s episodes, and the DDS exchange time per tick (sim
# publishes tick k -> both commands of tick k received), median and p99,
# as measured by syncarm-sim. Prints one line per run and a summary.
#   tests/bench/sil/bench_sil.sh [BUILD_DIR] [RUNS] [SEED]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
build=${1:-$root/build/default}
runs=${2:-3}
seed=${3:-1}
out=$(mktemp -d /tmp/syncarm-bench-sil.XXXXXX)
echo "host: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), $(uname -r)"
for ((i = 1; i <= runs; i++)); do
  "$build/bin/syncarm-sil" --seed "$seed" --campaign nominal --no-reference --out "$out/run$i" \
    >"$out/run$i.txt" 2>/dev/null
  wall=$(awk '/^wall time/ {print $NF}' "$out/run$i.txt")
  xrt=$(awk '/^x real time/ {print $NF}' "$out/run$i.txt")
  p50=$(awk '/exchange\/tick p50/ {print $NF}' "$out/run$i.txt")
  p99=$(awk '/exchange\/tick p99/ {print $NF}' "$out/run$i.txt")
  res=$(awk '/ticks resent/ {print $NF}' "$out/run$i.txt")
  echo "run $i: 420 s simulated in $wall s wall = ${xrt}x real time; DDS exchange/tick p50 $p50 us, p99 $p99 us; $res ticks resent"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$out"
