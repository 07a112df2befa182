# The FSW's codec and master, against hand-computed bytes and against the
# virtual drives of hil/bridge (the bus partner a test needs).
syncarm_add_gtest(test_fsw_canopen
  SOURCES test_codec.cpp test_master_faults.cpp test_udp_rig.cpp test_candump_replay.cpp
          test_can_joint_bus.cpp test_bus_silent.cpp
  LIBS syncarm_canopen syncarm_can_joint_bus syncarm_can_loop syncarm_drives syncarm_candump_log
       syncarm_alloc_counter LABELS "unit;threads")
target_compile_definitions(test_fsw_canopen PRIVATE
  SYNCARM_CANOPEN_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
