#!/bin/bash
# One syncarm-mc campaign as one MPI job: srun starts the ranks directly
# (PMIx: Debian's OpenMPI 4.1 has no PMI-2 client, so --mpi=pmi2 fails).
# Submitted by slurm-mc:  sbatch --ntasks N mc.sbatch <syncarm-mc options>
# SYNCARM_MC: the syncarm-mc binary; SYNCARM_SRUN_MPI: srun's MPI plugin.
#SBATCH --job-name=syncarm-mc
set -euo pipefail
# srun 22.05 does not inherit --cpus-per-task from the allocation: pass it on.
exec srun --mpi="${SYNCARM_SRUN_MPI:-pmix}" --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" \
  "${SYNCARM_MC:?SYNCARM_MC names the syncarm-mc binary}" "$@"
