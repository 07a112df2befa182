# syncarm_collision: the simulator's collision truth (FCL, sim only; issue 28).
# Without FCL (SYNCARM_COLLISION_TRUTH OFF: the aarch64 cross build) the
# library still links, and CollisionTruth::configure throws: a campaign there
# runs with --no-collision-truth or fails, naming the option.
if(SYNCARM_COLLISION_TRUTH)
  find_package(fcl REQUIRED)
  add_library(syncarm_collision STATIC collision_truth.cpp contract.cpp)
  target_link_libraries(syncarm_collision PRIVATE fcl)
else()
  add_library(syncarm_collision STATIC collision_truth_unavailable.cpp contract.cpp)
endif()
target_link_libraries(syncarm_collision PUBLIC syncarm_gnc syncarm_model syncarm_sim_config
                                        PRIVATE syncarm_warnings)
