#!/bin/bash
# One task of a job array: runs its shard of the campaign (episodes with
# index % COUNT == ID) into DIR/journal; mc_merge.sbatch writes the files.
# Submitted by slurm-mc:  sbatch --array=0-(T-1) mc_shard.sbatch <syncarm-mc options>
#SBATCH --job-name=syncarm-mc-shard
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?mc_shard.sbatch runs as a job array (sbatch --array)}"
exec "${SYNCARM_MC:?SYNCARM_MC names the syncarm-mc binary}" "$@" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
