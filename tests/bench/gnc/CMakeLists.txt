add_executable(bench_gnc bench_gnc.cpp bench_clearance.cpp bench_rta.cpp)
target_compile_definitions(bench_gnc PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_gnc PRIVATE syncarm_mc benchmark::benchmark syncarm_warnings)
