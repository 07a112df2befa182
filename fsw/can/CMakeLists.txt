# syncarm_can: the CAN port interface and the transports of the flight
# process (SocketCAN, cannelloni CAN-over-UDP). See README.md.
add_library(syncarm_can STATIC can_common.cpp cannelloni_codec.cpp fd_wait.cpp socketcan_port.cpp
                        udp_port.cpp)
target_link_libraries(syncarm_can PUBLIC syncarm_core PRIVATE syncarm_warnings)

# syncarm_can_loop: the in-memory bus of the host tests, benchmarks and fuzzer
# (a CanPort with fault hooks); the flight process does not link it.
add_library(syncarm_can_loop STATIC loop_bus.cpp)
target_link_libraries(syncarm_can_loop PUBLIC syncarm_can PRIVATE syncarm_warnings)
