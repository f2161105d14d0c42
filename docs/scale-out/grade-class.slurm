#!/bin/bash
# Grade a whole class on a Slurm cluster: one array task a shard (docs/batch.md, "Scale-out").
#   jobid=$(sbatch --parsable grade-class.slurm)
#   sbatch --dependency=afterany:"$jobid" merge-class.slurm
# Run both from the folder that holds submissions/; shadergrade must be on PATH on the nodes, and
# Mesa's EGL installed there (`shadergrade doctor --software` says what is missing).
#SBATCH --job-name=grade-class
#SBATCH --array=1-4
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=grade-class-%a.log
set -euo pipefail
SHARDS=4               # the array's size above
ASSIGNMENT=${ASSIGNMENT:-phong}
SUBMISSIONS=${SUBMISSIONS:-submissions}
OUT=${OUT:-graded}
shadergrade batch "$SUBMISSIONS" --assignment "$ASSIGNMENT" --software \
    --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-2}" \
    --out "$OUT/shard-$SLURM_ARRAY_TASK_ID"
