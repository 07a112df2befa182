# Timing tests of the executive (ctest label timing) and the jitter benchmark tool.
syncarm_add_gtest(test_exec_timing
  SOURCES test_let_determinism.cpp test_zero_heap.cpp test_overrun.cpp test_watchdog.cpp
          test_ports.cpp test_lockstep_io.cpp test_modes.cpp test_event_log.cpp test_config.cpp test_realtime.cpp
          test_futex_word.cpp test_cpu_pinning.cpp
  LIBS syncarm_exec syncarm_alloc_counter
  LABELS timing)

# bin/syncarm-jitter: realtime release-jitter benchmark (driven by tests/timing/jitter.sh;
# not a ctest test: it runs for a minute and measures wall time).
add_executable(syncarm-jitter jitter_main.cpp)
target_link_libraries(syncarm-jitter PRIVATE syncarm_exec syncarm_warnings)

# bin/syncarm-handoff: one rate-group hand-off, the pre-issue-30 PI condvar against FutexWord,
# alternating in one run (a benchmark, not a ctest test).
add_executable(syncarm-handoff handoff_main.cpp)
target_link_libraries(syncarm-handoff PRIVATE syncarm_exec syncarm_warnings)
