# fsw/app unit tests: one file per component (control, guidance with the
# network law, telemetry, nav input's edge check), each driving the real
# component — through a FlightCore on its lockstep clock where it runs on the
# executive (core_rig.hpp) — against SPEC §5-§8 written out. No DDS domain.
syncarm_add_gtest(test_fsw_app
  SOURCES test_control_task.cpp test_guidance_task.cpp test_telemetry_task.cpp
          test_nav_input.cpp
  LIBS syncarm_flight_app syncarm_policy_fixtures
  LABELS unit)
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_app_no_heap
  SOURCES test_app_no_heap.cpp
  LIBS syncarm_flight_app syncarm_policy_fixtures syncarm_alloc_counter
  LABELS unit)
