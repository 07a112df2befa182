#pragma once
// This process's place in an MPI job, or a world of one. syncarm-mc joins
// MPI only when a launcher started it as a rank (mpirun, or srun with an MPI
// plugin: the environment says so); run by hand it never calls MPI at all.

#include <string>

namespace syncarm::tools {

struct World {
  int rank = 0;
  int size = 1;
  bool mpi = false;  ///< MPI_Init was called (finalize at exit)
};

/// Joins MPI if a launcher started this process as a rank. Throws
/// std::runtime_error when the environment asks for MPI that this build or
/// the launch cannot give (e.g. srun with several tasks but no MPI plugin).
World joinWorld(int& argc, char**& argv);

/// Leaves MPI cleanly (every rank must call it).
void leaveWorld(const World& w);

/// Ends every rank of the job with `code` (after a failure on one rank).
[[noreturn]] void abortWorld(const World& w, int code);

}  // namespace syncarm::tools
