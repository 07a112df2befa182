# syncarm_collision: the simulator's collision truth (FCL, sim only; issue 28).
find_package(fcl REQUIRED)
add_library(syncarm_collision STATIC collision_truth.cpp)
target_link_libraries(syncarm_collision PUBLIC syncarm_gnc syncarm_model syncarm_sim_config
                                        PRIVATE fcl syncarm_warnings)
