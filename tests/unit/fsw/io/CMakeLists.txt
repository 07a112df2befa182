# fsw/io unit tests: telecommand handling, GncTask's boundary logic and
# faults, the flight process's mode transitions — all without a DDS domain
# (the generated C structs of syncarm.h only).
syncarm_add_gtest(test_fsw_io
  SOURCES test_telecommand_fields.cpp test_telecommand_repeat_and_ping.cpp
          test_telecommand_table_commands.cpp test_telecommand_mode.cpp
          test_gnc_task_boundary.cpp test_gnc_task_faults.cpp test_flight_modes.cpp
  LIBS syncarm_fsw_app syncarm_policy_fixtures
  LABELS unit)
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_io_no_heap
  SOURCES test_io_no_heap.cpp
  LIBS syncarm_fsw_app syncarm_policy_fixtures syncarm_alloc_counter
  LABELS unit)
