# The simulator's collision truth (FCL; issue 28): hand-computed cases, the
# branch and bound against FCL on every pair, the runner's and the sim
# truth's `collision` termination. A build without it (SYNCARM_COLLISION_TRUTH
# OFF: the aarch64 cross build) registers the test as failing, saying why.
if(SYNCARM_COLLISION_TRUTH)
  syncarm_add_gtest(test_sim_collision
    SOURCES test_collision_truth.cpp
    LIBS syncarm_mc syncarm_collision
    LABELS unit)
else()
  syncarm_unrunnable_test(test_sim_collision
    "this build has no collision truth (SYNCARM_COLLISION_TRUTH=OFF: no FCL)" unit)
endif()
