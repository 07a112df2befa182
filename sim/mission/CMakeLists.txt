# syncarm_mission: the in-process lockstep mission (flight GNC components on
# the executive + the plant). Its command line: toolchain/cli/mission.
add_library(syncarm_mission STATIC lockstep_mission.cpp)
target_link_libraries(syncarm_mission PUBLIC syncarm_gnc_app syncarm_mc PRIVATE syncarm_warnings)
