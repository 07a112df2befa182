#!/bin/sh
# In the guest: records the bus with candump while the master and seven
# drives run 100 ticks over vcan0, then decodes the recording.
. "$(dirname "$0")/candump_record.sh"
bin=$1
dir=${SYNCARM_OUT:-/tmp}
rec=$dir/bus.candump.log
export SYNCARM_VCAN_TICKS=100
candump_start "$rec"
"$bin" --gtest_filter='VcanRig.MasterAndSevenDrives*'
rc=$?
candump_stop
[ $rc -ne 0 ] && exit $rc
echo "guest_candump: $(wc -l <"$rec") frames recorded in $rec"
SYNCARM_CANDUMP_LOG=$rec "$bin" --gtest_filter='VcanInterop.CandumpRecording*'
