#!/bin/sh
# In the vcan guest (tests/sil/vcan/run_vcan.sh): the SIL on a faulty
# loopback. For each condition and run, a network namespace of its own whose
# lo carries the condition's tc netem qdisc (none for the clean run) under a
# prio root: everything goes through netem (band 1:2) unless a filter sends
# it to the clean band 1:1 (the "can" run does so for its CAN-over-UDP
# ports). NetemRun.* runs inside it, `tc -s qdisc` says what netem dropped;
# then NetemCompare.* (outside) asserts on the records.
# guest_netem.sh TEST_SIL_NETEM [RUNS [STEPS]]: RUNS (default "dds free
# blackout") picks the runs, STEPS the agent steps of an episode (20).
# Runs: dds (joint path DDS), can (CAN-over-UDP, netem on the DDS legs, the
# tunnel exempt), tunnel (CAN-over-UDP, netem on the tunnel too), free
# (free-running, DDS); then a blackout beyond the stale bound (free-running).
# SYNCARM_NETEM_ONLY="loss1 ..." restricts the conditions (by hand).
set -u
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
bin=$1
runs=" ${2:-dds free blackout} "
export SYNCARM_NETEM_STEPS="${3:-${SYNCARM_NETEM_STEPS:-20}}"
out=${SYNCARM_OUT:?run through run_vcan.sh --out}
# ip netns keeps its namespace handles under /run/netns; the host's /run
# is read-only here (9p), so a tmpfs of the guest's own.
for tool in ip tc; do
  command -v $tool >/dev/null || { echo "guest_netem: no $tool on this host (package iproute2: toolchain/bootstrap --qemu)"; exit 98; }
done
mount -t tmpfs tmpfs /run || exit 95
mkdir -p /run/netns
rm -f "$out"/*.rec "$out"/*.qdisc "$out"/netem_tables.md
# name and netem arguments ("" clean), one per line: the conditions of docs/sil.md.
conditions='clean|
loss1|loss 1%
loss5|loss 5%
delay|delay 2ms 1ms
reorder|delay 2ms reorder 25% 50%'
fails=0
# run_in COND NETEM PATH FILTER [ENV...]
run_in() {
  cond=$1 spec=$2 path=$3 filter=$4
  shift 4
  ns=netem-$cond-$path
  if ! ip netns add "$ns" || ! ip -n "$ns" link set lo up; then
    echo "guest_netem: no namespace $ns"
    exit 96
  fi
  if [ -n "$spec" ]; then
    # shellcheck disable=SC2086  # the netem arguments are words
    { ip netns exec "$ns" tc qdisc add dev lo root handle 1: prio bands 2 priomap 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 &&
      ip netns exec "$ns" tc qdisc add dev lo parent 1:2 handle 20: netem $spec; } ||
      { echo "guest_netem: tc netem $spec failed"; exit 97; }
  fi
  t0=$(date +%s.%N)
  # Each run bounded: a hung run fails alone, the guest goes on.
  timeout -k 5 "${SYNCARM_NETEM_RUN_S:-150}" ip netns exec "$ns" env "$@" SYNCARM_NETEM_COND="$cond" SYNCARM_NETEM_PATH="$path" \
    "$bin" --gtest_filter="$filter" || fails=$((fails + 1))
  echo "guest_netem: $cond $path: $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }') s"
  ip netns exec "$ns" tc -s qdisc show dev lo >"$out/$cond.$path.qdisc"
  ip netns del "$ns"
}
# Lockstep: the FSW's stale timeout far above a TCG stall (as guest_sil.sh);
# free-run: the flight one.
echo "$conditions" | {
  while IFS='|' read -r cond spec; do
    case " ${SYNCARM_NETEM_ONLY:-$cond} " in *" $cond "*) ;; *) continue ;; esac
    exempt=1
    [ -z "$spec" ] && exempt=0  # clean: no prio root to filter on
    for run in dds can tunnel free; do
      case "$runs" in *" $run "*) ;; *) continue ;; esac
      case $run in
        dds|tunnel) run_in "$cond" "$spec" $run 'NetemRun.Lockstep' SYNCARM_SIL_STALE_MS=5000 ;;
        can) run_in "$cond" "$spec" can 'NetemRun.Lockstep' SYNCARM_SIL_STALE_MS=5000 \
               SYNCARM_NETEM_EXEMPT_TUNNEL=$exempt ;;
        free) run_in "$cond" "$spec" free 'NetemRun.FreeRun' -u SYNCARM_SIL_STALE_MS ;;
      esac
    done
  done
  exit $fails
} || fails=1
case "$runs" in
  *" blackout "*) run_in blackout "" free 'NetemRun.FreeRunBlackout' -u SYNCARM_SIL_STALE_MS ;;
esac
names=${SYNCARM_NETEM_ONLY:-$(echo "$conditions" | cut -d'|' -f1 | tr '\n' ' ')}
compare='NetemCompare.*'
case "$runs" in *" free "*) ;; *) compare='NetemCompare.Lockstep*' ;; esac
SYNCARM_NETEM_RUNS="$runs" SYNCARM_NETEM_CONDITIONS="$names" "$bin" --gtest_filter="$compare" ||
  fails=$((fails + 1))
[ $fails -eq 0 ]
