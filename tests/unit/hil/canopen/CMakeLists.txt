syncarm_add_gtest(test_hil_canopen
  SOURCES test_node.cpp
  LIBS syncarm_canopen_node LABELS unit)
