# SIL over the CAN joint path (issue 8): syncarm-sim + syncarm-fsw +
# syncarm-bridge, CAN-over-UDP on loopback (label sil). The SocketCAN twin
# (test_sil_vcan) runs only inside the vcan guest (tests/sil/vcan).
syncarm_add_gtest(test_sil_can
  SOURCES test_sil_can.cpp
  LIBS syncarm_sil_fixture
  LABELS sil)

add_executable(test_sil_vcan test_sil_vcan.cpp)
target_link_libraries(test_sil_vcan PRIVATE syncarm_sil_fixture syncarm_canopen syncarm_candump_log GTest::gtest
                      GTest::gtest_main syncarm_warnings)

# Processes that die (issue 15): the bridge (the seven drives) killed and restarted.
syncarm_add_gtest(test_sil_can_restart
  SOURCES test_sil_can_restart.cpp
  LIBS syncarm_sil_fixture
  LABELS sil)
