syncarm_add_gtest(test_fsw_can
  SOURCES test_cannelloni.cpp test_cannelloni_batches.cpp test_udp_port.cpp test_loop_bus.cpp
  LIBS syncarm_can syncarm_can_loop LABELS unit)
