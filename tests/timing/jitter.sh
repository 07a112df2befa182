#!/usr/bin/env bash
# Release-jitter benchmark of the executive beside cyclictest (SPEC §7, issues 4 and 13).
#
#   tests/timing/jitter.sh [BUILD_DIR] [SECONDS]
#     BUILD_DIR  build tree holding bin/syncarm-jitter (default build/default)
#     SECONDS    measured time of each executive mode, and of its cyclictest (default 60)
#   env THREADINGS="per-group single"  executive modes to run (default: per-group)
#   env CHUNK=15       seconds per slice (see below)
#   env JITTER_ARGS=   extra syncarm-jitter arguments for every mode (e.g. --no-rt)
#   env VARIANTS='label=command args;label=command args'  runs these syncarm-jitter
#                      commands instead of the THREADINGS ones (e.g. a before/after pair)
#
# Realtime mode at 100 Hz (10 ms): the executive (bin/syncarm-jitter, synthetic
# mission on the flight table) and cyclictest run *at the same time*, both
# pinned to CPU 0, same interval, same SCHED_FIFO priority (the executive's
# driver priority), half a period apart, while a CPU hog spins on CPU 1. On a
# shared, virtualized host the worst samples are host stalls (up to ~100 ms on
# the machine this was written on): run side by side, both see the same
# stalls and their maxima compare; run one after the other, they compare two
# different minutes of someone else's load.
# Phases: one side at 0.5 ms after each multiple of 10 ms on CLOCK_MONOTONIC,
# the other at 5.5 ms (executive --phase-us, cyclictest --secaligned),
# swapped from one slice to the next. Both are off the kernel's tick grid
# (multiples of 1/HZ on CLOCK_MONOTONIC): at phase 0 and HZ=250 every other
# wake-up shares the tick's interrupt (+15-25 µs at p50 here). The swap
# matters too: on a loaded PREEMPT_NONE guest, wake-ups 0.5 and 2.5 ms after
# a tick had twice the p99 of wake-ups 1.5 and 3.5 ms after one, so a fixed
# pair of phases favours one side.
# SECONDS is cut into an even number of slices of about CHUNK seconds; each
# round runs one slice of every mode (order rotating), each with its own
# cyclictest. Slices are merged as histograms (1 µs bins, floor µs as
# cyclictest counts; samples past 4 ms ranked above the last bin, max exact;
# a control release the executive lost to a deadline miss counts as past
# 4 ms, as cyclictest counts every period however late) and ranked alike. Prints p50/p99/max of the control group's
# release jitter (and of the driver's wake-up) against the cyclictest that ran
# beside it, and the goal: p99 <= 1.5 x cyclictest p99, max <= 2 x cyclictest max.
# Then, per run, the hand-off (control release p50 - driver wake-up p50 of each
# slice; the executive's own cost, issue 30): the median over its slices.
# Not a ctest test: it takes minutes and measures wall time (STYLE §13).
set -euo pipefail

BUILD=${1:-build/default}
SECS=${2:-60}
THREADINGS=${THREADINGS:-per-group}
CHUNK=${CHUNK:-15}
JITTER_ARGS=${JITTER_ARGS:-}
JITTER="$BUILD/bin/syncarm-jitter"
OUT="$BUILD/jitter"
INTERVAL_US=10000
PRIO=81  # the flight table's driver priority (one above control's 80)

[[ -x "$JITTER" ]] || { echo "jitter.sh: $JITTER missing; cmake --build $BUILD --target syncarm-jitter" >&2; exit 1; }
command -v cyclictest >/dev/null || { echo "jitter.sh: cyclictest missing (apt-get install rt-tests)" >&2; exit 1; }
mkdir -p "$OUT"
rm -f "$OUT"/*.hist "$OUT"/*.log

LABELS=() CMDS=()
if [[ -n "${VARIANTS:-}" ]]; then
  IFS=';' read -r -a ENTRIES <<< "$VARIANTS"
  for E in "${ENTRIES[@]}"; do LABELS+=("${E%%=*}"); CMDS+=("${E#*=}"); done
else
  for T in $THREADINGS; do LABELS+=("executive, $T"); CMDS+=("$JITTER --threading $T $JITTER_ARGS"); done
fi
NV=${#LABELS[@]}
ROUNDS=$(( (SECS + CHUNK - 1) / CHUNK ))
ROUNDS=$(( ROUNDS + ROUNDS % 2 ))          # even: each side gets each phase equally
CHUNK=$(( (SECS + ROUNDS - 1) / ROUNDS ))

NCPU=$(nproc)
RT_CPU=0
HOG_CPU=$(( NCPU > 1 ? 1 : 0 ))
taskset -c "$HOG_CPU" sh -c 'while :; do :; done' &
HOG=$!
trap 'kill "$HOG" 2>/dev/null || true' EXIT
echo "jitter.sh: $(uname -r), $NCPU CPUs, load before: $(cut -d' ' -f1-3 /proc/loadavg); hog pid $HOG on CPU $HOG_CPU; runs on CPU $RT_CPU"
echo "jitter.sh: $ROUNDS rounds x ${CHUNK}s of: ${LABELS[*]/%/;} cyclictest -p $PRIO"
if chrt -f "$PRIO" true 2>/dev/null; then echo "jitter.sh: SCHED_FIFO $PRIO permitted"; else echo "jitter.sh: SCHED_FIFO $PRIO REFUSED (figures are SCHED_OTHER)"; fi

PHASE_A_US=500                              # off the tick grid (see above)
PHASE_B_US=$(( PHASE_A_US + INTERVAL_US / 2 ))  # half a period later
runPair() {  # index round
  local ep=$PHASE_A_US cp=$PHASE_B_US
  if (( $2 % 2 )); then ep=$PHASE_B_US cp=$PHASE_A_US; fi
  # cyclictest: one thread, SCHED_FIFO at the driver's priority, absolute
  # clock_nanosleep (its default), mlockall, 1 µs histogram up to 4 ms. Both
  # start at the next full second of CLOCK_MONOTONIC (--secaligned,
  # --at-second) and count CHUNK seconds of periods from there (-l: -D would
  # count from cyclictest's launch), so they cover the same seconds.
  taskset -c "$RT_CPU" cyclictest -m -p "$PRIO" -i "$INTERVAL_US" -l "$(( CHUNK * 1000000 / INTERVAL_US ))" \
    --secaligned="$cp" -h 4000 -q > "$OUT/c$1-r$2.hist" &
  local cpid=$!
  # shellcheck disable=SC2086  # the command line is meant to split
  taskset -c "$RT_CPU" ${CMDS[$1]} --seconds "$CHUNK" --period-us "$INTERVAL_US" --phase-us "$ep" \
    --at-second --histogram "$OUT/v$1-r$2.hist" > "$OUT/v$1-r$2.log" || true
  wait "$cpid" || { echo "jitter.sh: cyclictest failed" >&2; exit 1; }
  grep -q '^RESULT' "$OUT/v$1-r$2.log" || { echo "jitter.sh: ${LABELS[$1]} failed, see $OUT/v$1-r$2.log" >&2; exit 1; }
}

for (( r = 0; r < ROUNDS; ++r )); do
  for (( j = 0; j < NV; ++j )); do runPair $(( (j + r) % NV )) "$r"; done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"

# merge COLUMN FILES...: prints "n p50 p99 max over1ms%" (µs) of the merged histograms.
merge() {
  local col=$1; shift
  awk -v col="$col" '
    /^[0-9]/ { cnt[$1 + 0] += $col; if ($1 + 0 > top) top = $1 + 0 }
    /^# Histogram Overflows:/ { over += $(col + 2) }
    /^# Max Latencies:/ { if ($(col + 2) + 0 > max) max = $(col + 2) + 0 }
    END {
      for (i = 0; i <= top; i++) { total += cnt[i]; if (i >= 1000) slow += cnt[i] }
      total += over; slow += over
      p50 = p99 = ">" top + 1  # the rank lies among the overflows: beyond the bins
      for (i = 0; i <= top; i++) { c += cnt[i]
        if (!a && c >= 0.5 * total) { a = 1; p50 = i }
        if (!b && c >= 0.99 * total) { b = 1; p99 = i } }
      printf "%d %s %s %d %.2f\n", total, p50, p99, max, total ? 100 * slow / total : 0 }' "$@"
}
# Where about 1 % of wake-ups land in someone else's non-preemptible section
# (ms long on a loaded PREEMPT_NONE kernel), p99 sits on the knee of the tail
# and swings by 2x between two cyclictests run side by side; the share of
# samples >= 1 ms says whether two tails really differ.
echo
echo "| run | n | p50 (µs) | p99 (µs) | max (µs) | >= 1 ms (%) | p99 / cyclictest p99 | max / cyclictest max |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
VERDICT=0 NA=0
for (( i = 0; i < NV; ++i )); do
  read -r CN C50 C99 CMAX CSLOW < <(merge 2 "$OUT"/c"$i"-r*.hist)
  for COL in 2 3; do
    read -r N P50 P99 MAX SLOW < <(merge "$COL" "$OUT"/v"$i"-r*.hist)
    R99=$(awk -v a="$P99" -v b="$C99" 'BEGIN { if (a !~ />/ && b !~ />/ && b > 0) printf "%.2f", a / b; else print "n/a" }')
    RMX=$(awk -v a="$MAX" -v b="$CMAX" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }')
    WHAT=$([[ $COL == 2 ]] && echo "control release" || echo "driver wake-up")
    echo "| ${LABELS[$i]}, $WHAT | $N | $P50 | $P99 | $MAX | $SLOW | $R99 | $RMX |"
    if [[ $COL == 2 && $R99 == n/a ]]; then NA=1; fi
    if [[ $COL == 2 ]] && ! awk -v a="$P99" -v b="$C99" -v m="$MAX" -v c="$CMAX" \
        'BEGIN { exit !(a !~ />/ && b !~ />/ && a <= 1.5 * b && m <= 2 * c) }'; then VERDICT=1; fi
  done
  echo "| cyclictest -p $PRIO -i $INTERVAL_US beside it | $CN | $C50 | $C99 | $CMAX | $CSLOW | 1.00 | 1.00 |"
done
echo
if (( VERDICT == 0 )); then echo "goal (control p99 <= 1.5 x cyclictest p99, max <= 2 x cyclictest max): met by every run"
else echo "goal (control p99 <= 1.5 x cyclictest p99, max <= 2 x cyclictest max): NOT met by every run"; fi
if (( NA )); then echo "(n/a: a p99 beyond the 4 ms histogram, i.e. > 1 % of wake-ups later than 4 ms: too noisy a host to compare)"; fi
echo
for (( i = 0; i < NV; ++i )); do
  # Slice log lines: "control release n=... p50=43.0 us ..." and "driver wake-up n=... p50=...".
  awk '$1 == "control" { sub("p50=", "", $4); c = $4 } $1 == "driver" { sub("p50=", "", $4); print c - $4 }' \
    "$OUT"/v"$i"-r*.log | sort -n | awk -v l="${LABELS[$i]}" '{ v[NR] = $1 }
    END { if (NR) printf "hand-off p50 (control p50 - driver p50, median of %d slices), %s: %.1f us (%.1f..%.1f)\n",
          NR, l, NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2, v[1], v[NR] }'
done
