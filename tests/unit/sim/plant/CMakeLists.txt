syncarm_add_gtest(test_sim_plant
  SOURCES test_plant.cpp test_step_convergence.cpp
  LIBS syncarm_plant syncarm_mc
  LABELS unit)
