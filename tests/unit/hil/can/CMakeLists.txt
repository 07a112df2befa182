syncarm_add_gtest(test_hil_can
  SOURCES test_candump_log.cpp
  LIBS syncarm_candump_log LABELS unit)
