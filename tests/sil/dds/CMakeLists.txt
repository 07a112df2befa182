# SIL over DDS (issue 7): syncarm-sim + syncarm-fsw as real processes on a
# private loopback domain per test, driven by the ground library.
syncarm_add_gtest(test_sil_dds
  SOURCES sil_fixture.cpp test_sil_equality.cpp test_sil_faults.cpp test_sil_upload.cpp
  LIBS syncarm_ground syncarm_policy_fixtures
  LABELS sil)
target_compile_definitions(test_sil_dds PRIVATE SYNCARM_BIN_DIR="$<TARGET_FILE_DIR:syncarm-fsw>"
                                                SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_sil_dds syncarm-fsw syncarm-sim)
