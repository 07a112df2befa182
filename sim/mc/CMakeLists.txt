# syncarm_mc: the in-process episode (reference closed loop) and campaign helpers.
add_library(syncarm_mc STATIC episode.cpp campaign.cpp)
target_link_libraries(syncarm_mc PUBLIC syncarm_gnc syncarm_plant syncarm_scenario syncarm_sim_config
                                 PRIVATE syncarm_warnings)
