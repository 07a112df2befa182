syncarm_add_gtest(test_sim_scenario
  SOURCES test_rng.cpp test_scenario.cpp
  LIBS syncarm_scenario syncarm_sim_config
  LABELS unit)
