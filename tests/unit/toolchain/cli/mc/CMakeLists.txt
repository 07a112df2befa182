# The campaign journal of syncarm mc: record framing, torn tails, resume, manifest.
syncarm_add_gtest(test_mc_journal SOURCES test_mc_journal.cpp LIBS syncarm_mc_journal LABELS unit)
target_include_directories(test_mc_journal PRIVATE ${PROJECT_SOURCE_DIR})
# replay.csv / replay.json of syncarm mc against series.csv, episodes.csv and
# an independent NumPy forward kinematics (Debian python3-numpy).
syncarm_target_runner(mc_tool syncarm-mc)
syncarm_tests_need(LABELS unit threads TARGETS syncarm-mc)  # its runner thread
add_test(NAME mc_replay_vs_numpy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_replay.py
                 --mc ${mc_tool} --work ${CMAKE_CURRENT_BINARY_DIR}/replay)
set_tests_properties(mc_replay_vs_numpy PROPERTIES LABELS "unit;threads" TIMEOUT 120)
