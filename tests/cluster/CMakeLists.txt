# A campaign through a real single-node Slurm (label cluster; README.md).
# The daemons come from Debian's munge and slurm-wlm; without them the test
# is registered as one that fails and names the packages.
syncarm_tests_need(LABELS cluster TARGETS syncarm-mc)
find_program(SYNCARM_SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(SYNCARM_SLURMD slurmd PATHS /usr/sbin)
find_program(SYNCARM_MUNGED munged PATHS /usr/sbin)
find_program(SYNCARM_SBATCH sbatch)
if(CMAKE_CROSSCOMPILING)
  syncarm_unrunnable_test(cluster.slurm_mc
    "the local Slurm runs host binaries: run it in the default preset" cluster)
elseif(NOT SYNCARM_SLURMCTLD OR NOT SYNCARM_SLURMD OR NOT SYNCARM_MUNGED OR NOT SYNCARM_SBATCH)
  syncarm_unrunnable_test(cluster.slurm_mc
    "needs munge and slurm-wlm (slurmctld, slurmd, munged, sbatch): apt-get install munge slurm-wlm openmpi-bin, then re-configure"
    cluster)
else()
  add_test(NAME cluster.slurm_mc
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_mc.sh $<TARGET_FILE:syncarm-mc>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_mc)
  # Its own ports, job ids and state folder make it parallel-safe; the lock
  # (shared with any other oversubscribed-MPI test) keeps two MPI jobs from
  # busy-polling the same 2 cores at once.
  set_tests_properties(cluster.slurm_mc PROPERTIES LABELS cluster TIMEOUT 240
                       RESOURCE_LOCK syncarm_mpi_ranks)
endif()

# syncarm-mc under mpirun (mc_mpi_test.py): the same bytes for N = 1, 2, 4
# ranks and mixed threads; a killed rank, then --resume.
find_program(SYNCARM_MPIRUN mpirun)
foreach(case identity resume)
  if(CMAKE_CROSSCOMPILING OR NOT SYNCARM_MPIRUN)
    syncarm_unrunnable_test(cluster.mc_mpi_${case}
      "needs mpirun (openmpi-bin) and a host build of syncarm-mc" cluster)
    continue()
  endif()
  add_test(NAME cluster.mc_mpi_${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mc_mpi_test.py
                   --mc $<TARGET_FILE:syncarm-mc> --work ${CMAKE_CURRENT_BINARY_DIR}/mc_mpi_${case}
                   --case ${case})
  set_tests_properties(cluster.mc_mpi_${case} PROPERTIES LABELS cluster TIMEOUT 300
                       RESOURCE_LOCK syncarm_mpi_ranks)
endforeach()
