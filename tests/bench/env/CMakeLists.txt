add_executable(bench_env bench_env.cpp)
target_compile_definitions(bench_env PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_env PRIVATE syncarm_batch_env benchmark::benchmark syncarm_warnings)
