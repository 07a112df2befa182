# syncarm_candump_log: candump -L lines <-> frames (ground and test tool; the
# CAN port and its transports are flight code: fsw/can). See README.md.
add_library(syncarm_candump_log STATIC candump_log.cpp)
target_link_libraries(syncarm_candump_log PUBLIC syncarm_can PRIVATE syncarm_warnings)
