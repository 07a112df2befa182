# syncarm_canopen: the FSW side of the CiA 301/402 subset of the joint bus:
# codec and master. See README.md.
add_library(syncarm_canopen STATIC codec.cpp master.cpp)
target_link_libraries(syncarm_canopen PUBLIC syncarm_can syncarm_core PRIVATE syncarm_warnings)

# fsw/io's JointBus over the master (header-only dependency on fsw/io's interface).
add_library(syncarm_can_joint_bus STATIC can_joint_bus.cpp)
target_link_libraries(syncarm_can_joint_bus PUBLIC syncarm_canopen PRIVATE syncarm_warnings)
