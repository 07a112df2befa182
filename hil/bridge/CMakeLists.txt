# syncarm_drives: the 7 virtual joint drives (CANopen nodes + JointIo) that
# syncarm-bridge puts between the CAN bus and the simulator. See README.md.
add_library(syncarm_drives STATIC drive_set.cpp)
target_link_libraries(syncarm_drives PUBLIC syncarm_canopen PRIVATE syncarm_warnings)
