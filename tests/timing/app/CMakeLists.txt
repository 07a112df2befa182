# Timing tests of the mission app (issue 4 item 5): bit equality with the
# in-process reference, zero heap over the full mission.
syncarm_add_gtest(test_app_mission
  SOURCES test_mission.cpp
  LIBS syncarm_mission syncarm_alloc_counter syncarm_policy_fixtures
  LABELS timing)
