#!/bin/sh
# In the guest: one SIL episode over vcan0 (SocketCAN, one socket per drive)
# recorded with candump, the same episode over CAN-over-UDP, then the
# recording decoded. $1: test_sil_vcan.
. "$(dirname "$0")/candump_record.sh"
bin=$1
export SYNCARM_SIL_STALE_MS=5000  # TCG: a slow tick is not a stale one
dir=${SYNCARM_OUT:-/tmp}
rec=$dir/sil.candump.log
candump_start "$rec"
"$bin" --gtest_filter='VcanSil.SocketCan*'
rc=$?
candump_stop
[ $rc -ne 0 ] && exit $rc
echo "guest_sil: $(wc -l <"$rec") frames recorded in $rec"
SYNCARM_CANDUMP_LOG=$rec "$bin" --gtest_filter='VcanSil.CandumpRecording*'
