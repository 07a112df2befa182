# fsw/app unit tests: one file per component (control, guidance with the
# network law, telemetry, nav input's edge check, the core's link to the I/O
# thread), each driving the real component — through a FlightCore on its
# lockstep clock where it runs on the executive (core_rig.hpp) — against
# SPEC §5-§8 written out; every bad value of the nav and joint inputs
# (test_input_values.cpp). No DDS domain.
syncarm_add_gtest(test_fsw_app
  SOURCES test_control_task.cpp test_guidance_task.cpp test_guidance_rta.cpp test_telemetry_task.cpp
          test_nav_input.cpp test_input_values.cpp test_core_link.cpp
  LIBS syncarm_flight_app syncarm_policy_fixtures
  LABELS "unit;threads")
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_app_no_heap
  SOURCES test_app_no_heap.cpp
  LIBS syncarm_flight_app syncarm_policy_fixtures syncarm_alloc_counter
  LABELS "unit;threads")
# syncarm-fsw's command line and key custody (--help, --flight, the test-key
# warning), no DDS: the runs stop at a CAN interface that does not exist.
syncarm_target_runner(fsw_exe syncarm-fsw)
syncarm_target_runner(image_tool syncarm-image)
add_test(NAME cli.fsw.keys_and_help
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fsw_cli_test.sh ${fsw_exe} ${image_tool} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.fsw.keys_and_help PROPERTIES LABELS unit)
syncarm_tests_need(LABELS unit TARGETS syncarm-fsw syncarm-image)
