# fsw/io: the DDS data model (IDL, compiled by idlc), the DDS adapters at the
# flight software's edge, the joint-bus interface and the telecommand handler. Cyclone DDS 0.10 (C API): see shared/notes/cyclonedds.md.
find_package(CycloneDDS 0.10 REQUIRED CONFIG)

# Generated C types: one INTERFACE target from idlc, wrapped in one static
# library so the generated .c compiles once (and without our warning flags).
idlc_generate(TARGET syncarm_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/syncarm.idl
              WARNINGS no-implicit-extensibility)
add_library(syncarm_dds_types STATIC)
target_link_libraries(syncarm_dds_types PRIVATE syncarm_idl_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(syncarm_dds_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# Adapters shared by the flight process, the simulator and the ground tools.
add_library(syncarm_io STATIC cyclone_freelist.cpp dds_endpoint.cpp dds_warmup.cpp serdata_pool.cpp topics.cpp dds_joint_bus.cpp telecommand.cpp)
target_link_libraries(syncarm_io PUBLIC syncarm_dds_types syncarm_exec syncarm_tables syncarm_core
                                 PRIVATE syncarm_warnings)
