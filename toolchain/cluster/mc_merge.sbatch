#!/bin/bash
# The merge step after a job array (--dependency=afterok:<array job>): reads
# DIR/journal/*.bin and writes the campaign's files; fails naming any
# missing episode.
# Submitted by slurm-mc:  sbatch --dependency=afterok:J mc_merge.sbatch <syncarm-mc options>
#SBATCH --job-name=syncarm-mc-merge
set -euo pipefail
exec "${SYNCARM_MC:?SYNCARM_MC names the syncarm-mc binary}" "$@" --merge
