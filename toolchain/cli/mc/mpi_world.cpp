#include "toolchain/cli/mc/mpi_world.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#if SYNCARM_MC_MPI
#include <mpi.h>
#endif

namespace syncarm::tools {
namespace {

bool envSet(const char* name) { return std::getenv(name) != nullptr; }

/// mpirun sets OMPI_COMM_WORLD_SIZE; srun --mpi=pmix sets PMIX_RANK; pmi2 sets PMI_SIZE.
bool startedAsRank() {
  return envSet("OMPI_COMM_WORLD_SIZE") || envSet("PMIX_RANK") || envSet("PMI_SIZE");
}

/// srun with several tasks and no MPI plugin would run N whole campaigns into one folder.
bool srunWithoutMpi() {
  const char* tasks = std::getenv("SLURM_STEP_NUM_TASKS");
  return tasks != nullptr && std::atoi(tasks) > 1 && !startedAsRank();
}

}  // namespace

World joinWorld(int& argc, char**& argv) {
  World w;
  if (srunWithoutMpi()) {
    throw std::runtime_error(
        "started by srun as one of several tasks without an MPI plugin: use srun --mpi=pmix");
  }
  if (!startedAsRank()) return w;
#if SYNCARM_MC_MPI
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  w.mpi = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
  if (provided < MPI_THREAD_SERIALIZED) {
    // Worker threads take turns on MPI: SERIALIZED is the least they need.
    std::fprintf(stderr, "syncarm mc: this MPI gives thread level %d, not MPI_THREAD_SERIALIZED\n",
                 provided);
    abortWorld(w, 1);
  }
  return w;
#else
  (void)argc;
  (void)argv;
  throw std::runtime_error("started as an MPI rank, but this syncarm-mc was built without MPI");
#endif
}

void leaveWorld(const World& w) {
#if SYNCARM_MC_MPI
  if (w.mpi) MPI_Finalize();
#else
  (void)w;
#endif
}

void abortWorld(const World& w, int code) {
#if SYNCARM_MC_MPI
  if (w.mpi) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)w;
#endif
  std::exit(code);
}

}  // namespace syncarm::tools
