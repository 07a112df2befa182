# fsw/io: the DDS data model (IDL, compiled by idlc), the DDS adapters at the
# flight software's edge, the joint-bus interface and the SIL flight process
# syncarm-fsw. Cyclone DDS 0.10 (C API): see shared/notes/cyclonedds.md.
find_package(CycloneDDS 0.10 REQUIRED CONFIG)

# Generated C types: one INTERFACE target from idlc, wrapped in one static
# library so the generated .c compiles once (and without our warning flags).
idlc_generate(TARGET syncarm_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/syncarm.idl
              WARNINGS no-implicit-extensibility)
add_library(syncarm_dds_types STATIC)
target_link_libraries(syncarm_dds_types PRIVATE syncarm_idl_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(syncarm_dds_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# Adapters shared by the flight process, the simulator and the ground tools.
add_library(syncarm_io STATIC dds_endpoint.cpp topics.cpp dds_joint_bus.cpp)
target_link_libraries(syncarm_io PUBLIC syncarm_dds_types syncarm_exec syncarm_core
                                 PRIVATE syncarm_warnings)

# The flight application (executive + GNC + tables + adapters).
add_library(syncarm_fsw_app STATIC flight_app.cpp gnc_task.cpp telemetry_task.cpp telecommand.cpp
                                   policy_guidance.cpp)
target_link_libraries(syncarm_fsw_app PUBLIC syncarm_io syncarm_gnc syncarm_nn syncarm_tables
                                      PRIVATE syncarm_warnings)

add_executable(syncarm-fsw fsw_main.cpp)
target_compile_definitions(syncarm-fsw PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(syncarm-fsw PRIVATE syncarm_fsw_app syncarm_can_joint_bus syncarm_sim_config syncarm_image_writer
                                          syncarm_warnings)
