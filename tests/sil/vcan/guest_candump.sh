#!/bin/sh
# In the guest: records the bus with candump while the master and seven
# drives run 100 ticks over vcan0, then decodes the recording.
bin=$1
dir=${SYNCARM_OUT:-/tmp}
rec=$dir/bus.candump.log
export SYNCARM_VCAN_TICKS=100
# -r: an 8 MiB socket buffer (SO_RCVBUFFORCE as root), so candump, sharing
# the one guest CPU with the rig, drops nothing.
candump -L -r 8388608 vcan0 >"$rec" &
dump=$!
sleep 1   # candump binds its socket
"$bin" --gtest_filter='VcanRig.MasterAndSevenDrives*'
rc=$?
# candump shares the one guest CPU and may still be draining its socket
# queue: stop it only once its log has stopped growing for 2 s (60 s at most).
last=-1
for i in $(seq 1 60); do
  now=$(wc -c <"$rec")
  [ "$now" = "$last" ] && break
  last=$now
  sleep 2
done
kill -TERM $dump
wait $dump
[ $rc -ne 0 ] && exit $rc
echo "guest_candump: $(wc -l <"$rec") frames recorded in $rec"
SYNCARM_CANDUMP_LOG=$rec "$bin" --gtest_filter='VcanInterop.CandumpRecording*'
