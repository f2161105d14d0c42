#!/bin/bash
# Merge the shards grade-class.slurm graded into one report (docs/batch.md, "Scale-out").
#SBATCH --job-name=merge-class
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --output=merge-class.log
set -euo pipefail
OUT=${OUT:-graded}
shadergrade merge "$OUT"/shard-* --out "$OUT/report"
