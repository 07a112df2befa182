# syncarm_canopen: the CiA 301/402 subset of the joint bus: codec, master (FSW
# side, used by fsw/io), node (drive side, used by the bridge). See README.md.
add_library(syncarm_canopen STATIC codec.cpp master.cpp node.cpp)
target_link_libraries(syncarm_canopen PUBLIC syncarm_can syncarm_core PRIVATE syncarm_warnings)
