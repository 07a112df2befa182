#!/bin/sh
# In the vcan guest: the SocketCAN benchmarks of bench_hil (and the others,
# for a same-machine comparison under TCG).
exec "$1" --benchmark_min_time=1 ${2:+--benchmark_filter=$2}
