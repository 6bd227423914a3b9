#!/usr/bin/env bash
# graspscope: deploy/slurm/merge.sbatch — combines a finished shard set (after shard.sbatch).
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID deploy/slurm/merge.sbatch TARGET
#
# TARGET is what the shards wrote to: eval's -o NAME.json, report's -o folder or synth's --out
# folder. afterok waits for every task of the array and never starts if one failed; merge
# itself also refuses a set with a missing or mismatched shard (exit 1, nothing written).
#SBATCH --job-name=graspscope-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=graspscope-merge-%j.out
set -euo pipefail

if (($# != 1)); then
  echo "merge.sbatch: give the merge target (NAME.json or the report/synth folder)" >&2
  exit 2
fi
exec "${GRASPSCOPE:-graspscope}" merge "$1"
