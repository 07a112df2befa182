# syncarm_core: what every fsw target links — the include root holding only
# fsw/ (fsw/CMakeLists.txt), so flight code cannot include sim/, hil/,
# toolchain/, policy/ or tests/ headers.
add_library(syncarm_core INTERFACE)
target_include_directories(syncarm_core INTERFACE ${SYNCARM_FSW_INCLUDE_ROOT})
