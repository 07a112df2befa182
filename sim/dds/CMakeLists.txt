# sim/dds: the SIL simulator process syncarm-sim (plant + scenario on DDS)
# and the episode scoring it shares with the reference runner.
find_package(CLI11 CONFIG REQUIRED)
add_library(syncarm_sim_dds STATIC sim_server.cpp)
target_link_libraries(syncarm_sim_dds PUBLIC syncarm_mc syncarm_io PRIVATE syncarm_warnings)

add_executable(syncarm-sim sim_main.cpp)
target_compile_definitions(syncarm-sim PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(syncarm-sim PRIVATE syncarm_sim_dds CLI11::CLI11 syncarm_warnings)
