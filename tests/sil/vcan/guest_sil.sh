#!/bin/sh
# In the guest: one SIL episode over vcan0 (SocketCAN, one socket per drive)
# recorded with candump, the same episode over CAN-over-UDP, then the
# recording decoded. $1: test_sil_vcan.
bin=$1
dir=${SYNCARM_OUT:-/tmp}
rec=$dir/sil.candump.log
candump -L -r 8388608 vcan0 >"$rec" &
dump=$!
sleep 1   # candump binds its socket
"$bin" --gtest_filter='VcanSil.SocketCan*'
rc=$?
# Let candump drain its queue (log stops growing for 2 s; 60 s at most).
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
echo "guest_sil: $(wc -l <"$rec") frames recorded in $rec"
SYNCARM_CANDUMP_LOG=$rec "$bin" --gtest_filter='VcanSil.CandumpRecording*'
