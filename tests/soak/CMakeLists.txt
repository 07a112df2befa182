# Soak and the zero-heap proof of the flight process (issue 15, item 5). See README.md.
add_library(syncarm_soak_rig STATIC soak_rig.cpp)
target_link_libraries(syncarm_soak_rig PUBLIC syncarm_ground syncarm_sil_slot PRIVATE syncarm_warnings)
target_compile_definitions(syncarm_soak_rig PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bin/syncarm-soak: N back-to-back full SIL episodes in one FSW lifetime.
add_executable(syncarm-soak soak_main.cpp)
target_link_libraries(syncarm-soak PRIVATE syncarm_soak_rig syncarm_image_writer syncarm_warnings)

# ctest -L soak (opt-in, toolchain/syncarm): 206 full episodes = 24.0 h of
# simulated time in continuous lockstep, the shipped policy, DDS joint path.
file(STRINGS ${PROJECT_SOURCE_DIR}/policy/images/DEFAULT syncarm_default_image LIMIT_COUNT 1)
add_test(NAME soak.FswFlatOver206Episodes
         COMMAND syncarm-soak --bin $<TARGET_FILE_DIR:syncarm-fsw> --out ${CMAKE_BINARY_DIR}/soak-out
                 --csv ${CMAKE_BINARY_DIR}/soak.csv --episodes 206 --guidance policy
                 --image ${PROJECT_SOURCE_DIR}/policy/images/${syncarm_default_image})
set_tests_properties(soak.FswFlatOver206Episodes PROPERTIES LABELS soak TIMEOUT 21600)
syncarm_tests_need(LABELS soak TARGETS syncarm-soak syncarm-fsw syncarm-sim syncarm-bridge)

# bin/syncarm-fsw-alloccount: syncarm-fsw's own sources with the per-thread
# allocation tracer (tests/support/alloc_trace.hpp) armed after start() and
# reported at shutdown. The flight binary compiles none of it.
add_executable(syncarm-fsw-alloccount ${PROJECT_SOURCE_DIR}/fsw/app/fsw_main.cpp
                                      ${PROJECT_SOURCE_DIR}/fsw/app/fsw_cli.cpp)
target_compile_definitions(syncarm-fsw-alloccount PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                          SYNCARM_ALLOC_TRACE=1)
target_link_libraries(syncarm-fsw-alloccount PRIVATE syncarm_flight_app syncarm_flight_config
                                                     syncarm_alloc_trace syncarm_warnings)
set_target_properties(syncarm-fsw-alloccount PROPERTIES ENABLE_EXPORTS ON)  # dladdr names our frames

# The zero-heap census (label sil, default run: ~15 s). Not in the sanitizer
# presets: there the runtime owns malloc and alloc_counter.cpp counts through
# its hook, inside which the tracer's backtrace() is not safe to call.
if(NOT SYNCARM_SANITIZE OR SYNCARM_SANITIZE STREQUAL "OFF")
  syncarm_add_gtest(test_fsw_alloc SOURCES test_fsw_alloc.cpp
                    LIBS syncarm_soak_rig syncarm_image_writer syncarm_exec LABELS sil)
  target_compile_definitions(test_fsw_alloc PRIVATE SYNCARM_BIN_DIR="$<TARGET_FILE_DIR:syncarm-fsw>"
                                                    SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_fsw_alloc syncarm-fsw-alloccount syncarm-sim syncarm-bridge)
endif()
