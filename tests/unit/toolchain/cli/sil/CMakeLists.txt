# The launcher's verdict (toolchain/cli/sil/verdict.*): SIL vs reference, field by field.
syncarm_add_gtest(test_sil_verdict SOURCES test_verdict.cpp LIBS syncarm_ground LABELS unit)
