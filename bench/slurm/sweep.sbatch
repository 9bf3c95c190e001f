#!/bin/bash
# A sweep as a SLURM job array: each array task runs its share of the points (silo sweep reads
# SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT when --shard is not given) into
# the same output folder on a shared file system; afterwards one `silo sweep --merge` assembles them.
#
#   sbatch --array=0-15 bench/slurm/sweep.sbatch assets/sweeps/paper.toml /shared/runs/paper
#   # when every task has finished (or: sbatch --dependency=afterany:<jobid> ... a merge job):
#   build/app/silo sweep --merge /shared/runs/paper
#
# Each task is one process with the node's cores for OpenMP (one silo run at a time); the settled-packing
# cache is per node unless SILO_CACHE_DIR points to a shared folder (writes are atomic: temp + rename).
#SBATCH --job-name=silo-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=24:00:00
#SBATCH --output=silo-sweep-%A_%a.log
set -euo pipefail
sweep="${1:?usage: sbatch --array=0-N bench/slurm/sweep.sbatch SWEEP.toml OUT_DIR}"
out="${2:?usage: sbatch --array=0-N bench/slurm/sweep.sbatch SWEEP.toml OUT_DIR}"
silo="${SILO:-$(dirname "$0")/../../build/app/silo}"
export OMP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-2}"
echo "task ${SLURM_ARRAY_TASK_ID:-?} of ${SLURM_ARRAY_TASK_COUNT:-?} on $(hostname): $sweep -> $out"
exec "$silo" sweep "$sweep" --out "$out"
