syncarm_add_gtest(test_hil_can
  SOURCES test_cannelloni.cpp test_udp_port.cpp test_loop_bus.cpp test_candump_log.cpp
  LIBS syncarm_can LABELS unit)
