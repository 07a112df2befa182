# SIL over DDS (issue 7): syncarm-sim + syncarm-fsw as real processes on a
# private loopback domain per test, driven by the ground library.
add_library(syncarm_sil_fixture STATIC sil_fixture.cpp)
target_link_libraries(syncarm_sil_fixture PUBLIC syncarm_ground syncarm_sil_slot syncarm_policy_fixtures syncarm_canopen GTest::gtest
                      PRIVATE syncarm_warnings)
target_compile_definitions(syncarm_sil_fixture PUBLIC SYNCARM_BIN_DIR="$<TARGET_FILE_DIR:syncarm-fsw>"
                                                      SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(syncarm_sil_fixture syncarm-fsw syncarm-sim syncarm-bridge)

syncarm_add_gtest(test_sil_dds
  SOURCES test_sil_equality.cpp test_sil_faults.cpp test_sil_upload.cpp test_sil_multi_client.cpp
  LIBS syncarm_sil_fixture
  LABELS sil)

# Processes that die (issue 15): sim and FSW killed and restarted.
syncarm_add_gtest(test_sil_restart
  SOURCES test_sil_restart.cpp
  LIBS syncarm_sil_fixture
  LABELS sil)

# The SIL's replay (syncarm-sim --replay, the launcher's replay.json) equals
# the runner's for the same seed: a 6 s episode over the DDS joint path.
add_test(NAME sil.replay_equals_runner
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sil_replay.py
                 --sil $<TARGET_FILE:syncarm-sil> --mc $<TARGET_FILE:syncarm-mc>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/sil_replay)
set_tests_properties(sil.replay_equals_runner PROPERTIES LABELS sil TIMEOUT 180)
syncarm_tests_need(LABELS sil TARGETS syncarm-sil syncarm-mc)

# Run-time assurance on (issue 28): runner, lockstep mission, DDS and CAN SIL
# agree to the bit with the guard switching; the telemetry shows the guard.
syncarm_add_gtest(test_sil_rta
  SOURCES test_sil_rta.cpp
  LIBS syncarm_sil_fixture syncarm_lockstep
  LABELS sil)
