# syncarm_gnc_app: the flight GNC components on the executive (control,
# guidance, the network as a guidance law) and their port payloads. Used by
# every flight composition: syncarm-fsw (fsw/app) and the in-process
# mission (sim/mission). See README.md.
add_library(syncarm_gnc_app STATIC gnc_ports.cpp control_task.cpp guidance_task.cpp
                                   policy_guidance.cpp)
target_link_libraries(syncarm_gnc_app PUBLIC syncarm_exec syncarm_gnc syncarm_nn syncarm_tables
                                      PRIVATE syncarm_warnings)
