# The live tap's pure parts (toolchain/cli/tap): input checks, JSON lines, derived events.
find_package(nlohmann_json 3 REQUIRED)
syncarm_add_gtest(test_tap SOURCES test_tap.cpp
                  LIBS syncarm_tap nlohmann_json::nlohmann_json LABELS unit)
