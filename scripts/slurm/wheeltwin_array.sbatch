#!/bin/bash
# Runs a wheeltwin sweep as a Slurm job array on a cluster with a shared filesystem: task K
# of N runs the K-th share of the batch (from SLURM_ARRAY_TASK_ID/COUNT) into the shared
# output folder; afterwards `wheeltwin merge OUT` combines the shares into OUT/results.*.
#
#   sbatch --array=0-15 scripts/slurm/wheeltwin_array.sbatch OUT SCENARIO_OR_DIR...
#   # when all tasks are done (or: sbatch --dependency=afterok:<jobid> ... merge):
#   wheeltwin merge OUT
#
# Environment: WHEELTWIN (the wheeltwin executable; default: wheeltwin on PATH),
# WHEELTWIN_JOBS (threads per task; default SLURM_CPUS_PER_TASK or 1). A failed or
# preempted task can simply be resubmitted: finished runs are kept and not repeated.
# Exit status: wheeltwin batch's (0 all ok, 1 some run failed, 2 bad input, 4 interrupted).
#SBATCH --job-name=wheeltwin-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=wheeltwin-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-N-1 $0 OUT SCENARIO_OR_DIR..." >&2
  exit 2
fi
out=$1
shift
wheeltwin=${WHEELTWIN:-wheeltwin}
jobs=${WHEELTWIN_JOBS:-${SLURM_CPUS_PER_TASK:-1}}
mkdir -p "$out"
exec "$wheeltwin" batch "$@" --out "$out" --jobs "$jobs" --quiet
