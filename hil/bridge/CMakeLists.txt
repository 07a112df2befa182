# syncarm_drives: the 7 virtual joint drives (CANopen nodes + JointIo) that
# syncarm-bridge puts between the CAN bus and the simulator. See README.md.
add_library(syncarm_drives STATIC drive_set.cpp)
target_link_libraries(syncarm_drives PUBLIC syncarm_canopen_node PRIVATE syncarm_warnings)

# The drives' joints over DDS to the simulator, and the bridge process.
if(TARGET syncarm_io)
  add_library(syncarm_sim_joints STATIC sim_joints.cpp)
  target_link_libraries(syncarm_sim_joints PUBLIC syncarm_drives syncarm_io PRIVATE syncarm_warnings)

  find_package(CLI11 CONFIG REQUIRED)
  add_executable(syncarm-bridge bridge_main.cpp)
  target_compile_definitions(syncarm-bridge PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(syncarm-bridge PRIVATE syncarm_sim_joints syncarm_sim_config CLI11::CLI11
                                               syncarm_warnings)
endif()
