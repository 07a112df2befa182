# Sourced by the guest scripts: records vcan0 with candump -L while a test runs.
#   candump_start FILE   starts the recording (-r: an 8 MiB socket buffer,
#                        SO_RCVBUFFORCE as root, so candump, sharing the one
#                        guest CPU with the test, drops nothing)
#   candump_stop         waits until the log stopped growing for 2 s (60 s at
#                        most: candump may still be draining its queue), stops it
candump_start() {
  candump_log=$1
  candump -L -r 8388608 vcan0 >"$candump_log" &
  candump_pid=$!
  sleep 1   # candump binds its socket
}
candump_stop() {
  last=-1
  for i in $(seq 1 30); do
    now=$(wc -c <"$candump_log")
    [ "$now" = "$last" ] && break
    last=$now
    sleep 2
  done
  kill -TERM "$candump_pid"
  wait "$candump_pid"
}
