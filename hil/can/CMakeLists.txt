# syncarm_can: the CAN port interface and its transports (SocketCAN,
# cannelloni CAN-over-UDP, in-memory loop). See README.md.
add_library(syncarm_can STATIC
  can_common.cpp
  cannelloni_codec.cpp
  candump_log.cpp
  loop_bus.cpp
  socketcan_port.cpp
  udp_port.cpp)
target_link_libraries(syncarm_can PUBLIC syncarm_core PRIVATE syncarm_warnings)
