syncarm_add_gtest(test_hil_canopen
  SOURCES test_codec.cpp test_node.cpp test_master_faults.cpp test_udp_rig.cpp test_candump_replay.cpp
          test_can_joint_bus.cpp
  LIBS syncarm_canopen syncarm_can_joint_bus syncarm_drives syncarm_alloc_counter LABELS unit)
target_compile_definitions(test_hil_canopen PRIVATE
  SYNCARM_CANOPEN_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
