# bin/syncarm-fsw-mission: one lockstep episode through the executive
# (sim/mission). Ground-side main: it reads the scenario file (sim/config throws).
add_executable(syncarm-fsw-mission main.cpp)
target_link_libraries(syncarm-fsw-mission PRIVATE syncarm_mission syncarm_image_writer syncarm_warnings)
target_compile_definitions(syncarm-fsw-mission PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
