# syncarm_gnc_app: the flight GNC components on the executive (control,
# guidance) and their port payloads. Used by every flight composition:
# syncarm-fsw (fsw/app) and the lockstep run (toolchain/cli/lockstep).
# See README.md.
add_library(syncarm_gnc_app STATIC gnc_ports.cpp control_task.cpp guidance_task.cpp gnc_wiring.cpp)
target_link_libraries(syncarm_gnc_app PUBLIC syncarm_exec syncarm_gnc syncarm_nn syncarm_tables
                                      PRIVATE syncarm_warnings)

# syncarm_flight_app: the components at the DDS / joint-bus edge (nav input,
# command output, telemetry, telecommands), the core's link to the I/O
# thread, its lockstep I/O loop and the topology of syncarm-fsw
# (flight_topology: every instance and connection, the CAN joint bus too).
add_library(syncarm_flight_app STATIC nav_input.cpp command_output.cpp telemetry_task.cpp
                                      telecommand_input.cpp core_link.cpp flight_loop.cpp
                                      flight_topology.cpp)
target_link_libraries(syncarm_flight_app PUBLIC syncarm_gnc_app syncarm_io syncarm_tables
                                                syncarm_can_joint_bus PRIVATE syncarm_warnings)

# bin/syncarm-fsw: the SIL flight process (flight_topology.hpp).
add_executable(syncarm-fsw fsw_main.cpp fsw_cli.cpp)
target_compile_definitions(syncarm-fsw PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(syncarm-fsw PRIVATE syncarm_flight_app syncarm_flight_config syncarm_warnings)
