# The simulator's collision truth (FCL; issue 28): hand-computed cases, the
# screen against FCL on every pair, the runner's and the sim truth's
# `collision` termination.
syncarm_add_gtest(test_sim_collision
  SOURCES test_collision_truth.cpp
  LIBS syncarm_mc syncarm_collision
  LABELS unit)
