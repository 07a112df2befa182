#!/bin/sh
# In the vcan guest: one SIL episode with the drives on vcan0 (SocketCAN, one
# socket per drive), for a figure with a given policy (docs/hil.md).
#   run_vcan.sh --out DIR -- tests/bench/hil/guest_sil_episode.sh BUILD/bin/syncarm-sil [SIL ARGS...]
bin=$1; shift
exec "$bin" --joint-bus can --can-transport socketcan --can-if vcan0 --stale-timeout-ms 5000 \
  --out "${SYNCARM_OUT:-/tmp}/sil" "$@"
