# syncarm_exec: the fixed-rate executive (SPEC §7). See README.md.
find_package(Threads REQUIRED)
add_library(syncarm_exec STATIC
  event_log.cpp
  executive.cpp
  futex_word.cpp
  health.cpp
  lockstep_clock.cpp
  mode_manager.cpp
  names.cpp
  rate_group.cpp
  realtime_clock.cpp
  rt_thread.cpp)
target_link_libraries(syncarm_exec PUBLIC syncarm_core Threads::Threads PRIVATE syncarm_warnings)
