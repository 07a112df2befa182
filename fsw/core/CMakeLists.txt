# syncarm_core: what every fsw target links — the include root holding only
# fsw/ (fsw/CMakeLists.txt), so flight code cannot include sim/, hil/,
# toolchain/, policy/ or tests/ headers — and the deterministic maths
# (det_math.hpp, issue 16). -ffp-contract=off here whatever the global flags:
# the error-free transformations of det_math need every product rounded.
add_library(syncarm_core STATIC det_math.cpp det_reduce.cpp)
target_include_directories(syncarm_core PUBLIC ${SYNCARM_FSW_INCLUDE_ROOT})
target_compile_options(syncarm_core PRIVATE -ffp-contract=off)
target_link_libraries(syncarm_core PRIVATE syncarm_warnings)
