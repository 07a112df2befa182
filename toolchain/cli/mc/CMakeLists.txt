find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# MPI: `mpirun -np N syncarm-mc` (episode_dispatch.cpp). Required on the host;
# a cross build without the target's MPI gets a one-process syncarm-mc.
find_package(MPI COMPONENTS C)
if(NOT MPI_C_FOUND AND NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "syncarm-mc needs MPI (OpenMPI: toolchain/bootstrap installs libopenmpi-dev)")
endif()
# The episode record, the journal and the campaign manifest (tested alone).
add_library(syncarm_mc_journal STATIC episode_record.cpp journal.cpp campaign_manifest.cpp)
target_link_libraries(syncarm_mc_journal PUBLIC syncarm_mc syncarm_nn
                                         PRIVATE nlohmann_json::nlohmann_json syncarm_warnings)
add_executable(syncarm-mc main.cpp guidance_factory.cpp mc_output.cpp episode_dispatch.cpp mpi_world.cpp)
target_compile_definitions(syncarm-mc PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              SYNCARM_MC_MPI=$<BOOL:${MPI_C_FOUND}>)
target_link_libraries(syncarm-mc PRIVATE syncarm_mc_journal syncarm_image_writer CLI11::CLI11 nlohmann_json::nlohmann_json
                                         Threads::Threads syncarm_warnings)
if(MPI_C_FOUND)
  # The C API only: mpi.h seen from C++ would pull in the deprecated C++ bindings.
  target_compile_definitions(syncarm-mc PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_link_libraries(syncarm-mc PRIVATE MPI::MPI_C)
endif()
