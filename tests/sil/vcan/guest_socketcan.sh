#!/bin/sh
# In the guest: the SocketCAN, rig and can-utils replay tests over vcan0.
# A skipped test fails the run (in the guest every one must run).
bin=$1
log=/tmp/socketcan.log
"$bin" --gtest_filter='SocketCan.*:VcanRig.*:VcanInterop.Canplayer*:VcanInterop.Cansend*' \
  ${SYNCARM_OUT:+--gtest_output=xml:$SYNCARM_OUT/socketcan.xml} >"$log" 2>&1
rc=$?
cat "$log"
if grep -q '^\[  SKIPPED \]' "$log"; then
  echo "guest_socketcan: tests were skipped inside the guest"
  [ $rc -eq 0 ] && rc=3
fi
exit $rc
