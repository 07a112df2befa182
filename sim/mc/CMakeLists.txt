# syncarm_mc: the in-process episode (reference closed loop) and campaign helpers.
add_library(syncarm_mc STATIC episode.cpp episode_truth.cpp initial_state.cpp campaign.cpp policy_guidance.cpp)
target_link_libraries(syncarm_mc PUBLIC syncarm_gnc syncarm_plant syncarm_scenario syncarm_sim_config syncarm_gnc_app
                                 PRIVATE syncarm_warnings)
