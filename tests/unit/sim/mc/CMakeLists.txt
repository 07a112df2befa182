syncarm_add_gtest(test_sim_mc
  SOURCES test_closed_loop.cpp test_episode.cpp
  LIBS syncarm_mc
  LABELS unit)
