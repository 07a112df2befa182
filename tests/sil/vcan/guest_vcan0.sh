#!/bin/sh
# In the guest: the smallest proof that the guest works, for the accelerator
# tests (check_accel.sh): a frame sent with cansend on vcan0 comes back
# through candump. Sent every 0.5 s (10 s at most) until candump has one: on
# a loaded host candump may bind its socket late.
rec=/tmp/vcan0.log
candump -n 1 vcan0 >"$rec" 2>&1 &
pid=$!
i=0
while kill -0 "$pid" 2>/dev/null && [ $i -lt 20 ]; do
  cansend vcan0 123#DEADBEEF || { echo "guest_vcan0: cansend failed"; kill "$pid"; exit 1; }
  sleep 0.5
  i=$((i + 1))
done
kill "$pid" 2>/dev/null
wait "$pid"
if grep -q '123 *\[4\] *DE AD BE EF' "$rec"; then
  echo "guest_vcan0: frame back after $i send(s): $(cat "$rec")"
  exit 0
fi
echo "guest_vcan0: no frame back in 10 s: $(cat "$rec")"
exit 1
