#!/usr/bin/env bash
# SIL benchmark (not a test): lockstep wall time against simulated time for
# full 420 s episodes, and the exchange time per tick (sim publishes tick k
# -> both commands of tick k received; over CAN that includes the bridge, the
# SYNC round and the drives), median and p99, as measured by syncarm-sim.
# Each run does every joint path in turn, so their ratio is taken under the
# same load. Prints one line per run and path.
#   tests/bench/sil/bench_sil.sh [BUILD_DIR] [RUNS] [SEED] [PATHS]
#   PATHS: space-separated from dds, udp, socketcan (default "dds udp";
#   socketcan needs vcan0, i.e. inside the vcan guest)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
build=${1:-$root/build/default}
runs=${2:-3}
seed=${3:-1}
paths=${4:-dds udp}
out=$(mktemp -d /tmp/syncarm-bench-sil.XXXXXX)
echo "host: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), $(uname -r)"
for ((i = 1; i <= runs; i++)); do
  for p in $paths; do
    case $p in
      dds) args=(--joint-bus dds) ;;
      udp) args=(--joint-bus can --can-transport udp) ;;
      socketcan) args=(--joint-bus can --can-transport socketcan --can-if "${SYNCARM_CAN_IF:-vcan0}") ;;
      *) echo "bench_sil: unknown path $p" >&2; exit 2 ;;
    esac
    r="$out/run$i-$p"
    "$build/bin/syncarm-sil" --seed "$seed" --campaign nominal --no-reference --out "$r" \
      "${args[@]}" >"$r.txt" 2>/dev/null
    wall=$(awk '/^wall time/ {print $NF}' "$r.txt")
    xrt=$(awk '/^x real time/ {print $NF}' "$r.txt")
    p50=$(awk '/exchange\/tick p50/ {print $NF}' "$r.txt")
    p99=$(awk '/exchange\/tick p99/ {print $NF}' "$r.txt")
    res=$(awk '/ticks resent/ {print $NF}' "$r.txt")
    hash=$(awk '/^state hash/ {print $(NF-1)}' "$r.txt")
    echo "run $i $p: 420 s simulated in $wall s wall = ${xrt}x real time; exchange/tick p50 $p50 us, p99 $p99 us; $res ticks resent; state hash $hash"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$out"
