# bench_hil: joint-bus figures: frames per tick, lockstep tick time over the
# in-memory bus, CAN-over-UDP and SocketCAN (vcan0, in the QEMU guest:
# tests/bench/hil/run_in_guest.sh), single-frame round-trip times.
add_executable(bench_hil bench_hil.cpp)
target_link_libraries(bench_hil PRIVATE syncarm_drives syncarm_canopen syncarm_can_loop benchmark::benchmark
                      syncarm_warnings)
