# syncarm_canopen_node: the drive side of the CiA 301/402 subset (one virtual
# joint drive), used by the bridge; the codec and master are flight code
# (fsw/canopen). See README.md.
add_library(syncarm_canopen_node STATIC node.cpp)
target_link_libraries(syncarm_canopen_node PUBLIC syncarm_canopen syncarm_core PRIVATE syncarm_warnings)
