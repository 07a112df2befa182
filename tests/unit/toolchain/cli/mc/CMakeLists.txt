# The campaign journal of syncarm mc: record framing, torn tails, resume, manifest.
syncarm_add_gtest(test_mc_journal SOURCES test_mc_journal.cpp LIBS syncarm_mc_journal LABELS unit)
target_include_directories(test_mc_journal PRIVATE ${PROJECT_SOURCE_DIR})
