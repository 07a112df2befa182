# Timing tests of the lockstep run (issue 4 item 5): bit equality with the
# in-process reference, zero heap over the full episode.
syncarm_add_gtest(test_app_lockstep
  SOURCES test_lockstep.cpp
  LIBS syncarm_lockstep syncarm_alloc_counter syncarm_policy_fixtures
  LABELS timing)
