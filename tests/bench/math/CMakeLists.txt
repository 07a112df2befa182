# bench_math: syncarm::det (fsw/core/det_math.hpp) against libm, ns per call.
add_executable(bench_math bench_math.cpp)
target_link_libraries(bench_math PRIVATE syncarm_core benchmark::benchmark syncarm_warnings)
