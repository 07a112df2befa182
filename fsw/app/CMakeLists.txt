# syncarm_app: the mission app (issue 4 item 5) — control and guidance tasks on
# the executive, the lockstep in-process mission (plant from sim/plant), and
# its LET-scheduled in-process reference. See README.md.
add_library(syncarm_app STATIC control_task.cpp guidance_task.cpp lockstep_mission.cpp
                               let_reference.cpp mission_ports.cpp)
target_link_libraries(syncarm_app PUBLIC syncarm_exec syncarm_gnc syncarm_plant syncarm_mc
                                  PRIVATE syncarm_warnings)

# bin/syncarm-fsw-mission (its ground-side main) lives in toolchain/cli/mission.
