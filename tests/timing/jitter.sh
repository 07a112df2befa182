#!/usr/bin/env bash
# Release-jitter benchmark of the executive beside cyclictest (SPEC §7, issue 4).
#
#   tests/timing/jitter.sh [BUILD_DIR] [SECONDS]
#     BUILD_DIR  build tree holding bin/syncarm-jitter (default build/default)
#     SECONDS    length of each run (default 60)
#   env THREADINGS="per-group single"  executive modes to run (default: per-group)
#
# Realtime mode at 100 Hz (10 ms): the executive (bin/syncarm-jitter, synthetic
# mission on the flight table) and then cyclictest, both pinned to CPU 0 with
# the same interval and the same SCHED_FIFO priority (the executive's driver
# priority), while a CPU hog spins on CPU 1. Prints p50/p99/max of release
# jitter and the ratio of p99s (goal: executive <= 1.5 x cyclictest).
# Not a ctest test: it takes minutes and measures wall time (STYLE §13).
set -euo pipefail

BUILD=${1:-build/default}
SECS=${2:-60}
THREADINGS=${THREADINGS:-per-group}
JITTER="$BUILD/bin/syncarm-jitter"
OUT="$BUILD/jitter"
INTERVAL_US=10000

[[ -x "$JITTER" ]] || { echo "jitter.sh: $JITTER missing; cmake --build $BUILD --target syncarm-jitter" >&2; exit 1; }
command -v cyclictest >/dev/null || { echo "jitter.sh: cyclictest missing (apt-get install rt-tests)" >&2; exit 1; }
mkdir -p "$OUT"

NCPU=$(nproc)
RT_CPU=0
HOG_CPU=$(( NCPU > 1 ? 1 : 0 ))
taskset -c "$HOG_CPU" sh -c 'while :; do :; done' &
HOG=$!
trap 'kill "$HOG" 2>/dev/null || true' EXIT
echo "jitter.sh: $(uname -r), $NCPU CPUs, load before: $(cut -d' ' -f1-3 /proc/loadavg); hog pid $HOG on CPU $HOG_CPU; runs on CPU $RT_CPU, ${SECS}s each"

PRIO=81
declare -A P50 P99 MAX
for T in $THREADINGS; do
  taskset -c "$RT_CPU" "$JITTER" --seconds "$SECS" --period-us "$INTERVAL_US" --threading "$T" | tee "$OUT/exec-$T.txt"
  read -r P50["$T"] P99["$T"] MAX["$T"] < <(sed -n 's/^RESULT p50_us=\([0-9.]*\) p99_us=\([0-9.]*\) max_us=\([0-9.]*\)$/\1 \2 \3/p' "$OUT/exec-$T.txt")
  PRIO=$(sed -n 's/.*driver prio \([0-9]*\).*/\1/p' "$OUT/exec-$T.txt")
done

# cyclictest: one thread, SCHED_FIFO at the driver's priority, absolute
# clock_nanosleep (its default), mlockall, 1 µs histogram up to 4 ms.
taskset -c "$RT_CPU" cyclictest -m -p "$PRIO" -i "$INTERVAL_US" -D "${SECS}s" -h 4000 -q > "$OUT/cyclictest.txt"
read -r C50 C99 CMAX < <(awk '
  /^# Max Latencies:/ { max = $4 + 0 }
  /^[0-9]/ { lat[n] = $1 + 0; cnt[n] = $2 + 0; total += $2; n++ }
  END {
    for (i = 0; i < n; i++) { c += cnt[i]; if (!a && c >= 0.5 * total) { a = 1; p50 = lat[i] }
                              if (!b && c >= 0.99 * total) { b = 1; p99 = lat[i] } }
    printf "%d %d %d\n", p50, p99, max }' "$OUT/cyclictest.txt")
echo "cyclictest (prio $PRIO, ${INTERVAL_US} us): p50=$C50 us p99=$C99 us max=$CMAX us"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "| run | p50 (µs) | p99 (µs) | max (µs) | p99 / cyclictest p99 |"
echo "| --- | ---: | ---: | ---: | ---: |"
for T in $THREADINGS; do
  RATIO=$(awk -v a="${P99[$T]}" -v b="$C99" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }')
  echo "| executive, $T, control release | ${P50[$T]} | ${P99[$T]} | ${MAX[$T]} | $RATIO |"
done
echo "| cyclictest -p $PRIO -i $INTERVAL_US | $C50 | $C99 | $CMAX | 1.00 |"
