#!/usr/bin/env bash
# graspscope: deploy/slurm/shard.sbatch — one shard of any batch verb, as a Slurm job array task.
#
#   sbatch --array=0-99 deploy/slurm/shard.sbatch eval DATASET --dump DUMP -o OUT/results.json
#
# Array task T of --array=A-B runs `graspscope VERB ARGS... --shard (T-A)/N` with
# N = SLURM_ARRAY_TASK_COUNT, so any contiguous range works (0-99 or 1-100); a step
# (--array=0-99:2) does not, and is refused below. A throttle (--array=0-99%10) is fine. With
# GRASPSCOPE_SHARDS=N set, task T runs --shard T/N instead (any list of task ids).
# GRASPSCOPE names the binary (default: graspscope on PATH). Rerunning a task is safe: it
# rewrites only its own files, atomically. Then merge.sbatch (submit.sh does both).
#SBATCH --job-name=graspscope-shard
#SBATCH --cpus-per-task=2
#SBATCH --output=graspscope-%A_%a.out
set -euo pipefail

: "${SLURM_ARRAY_TASK_ID:?submit this script as a job array: sbatch --array=0-(N-1) ...}"
: "${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT is not set (Slurm 18.08 or later needed)}"
if [[ -n ${GRASPSCOPE_SHARDS:-} ]]; then
  # The job's N given explicitly (submit.sh does): task ids are shard indices, so failed shards
  # can be resubmitted alone, e.g. GRASPSCOPE_SHARDS=100 sbatch --array=17,42 shard.sbatch ...
  index=$SLURM_ARRAY_TASK_ID
  count=$GRASPSCOPE_SHARDS
else
  min=${SLURM_ARRAY_TASK_MIN:-0}
  index=$((SLURM_ARRAY_TASK_ID - min))
  count=$SLURM_ARRAY_TASK_COUNT
  if [[ ${SLURM_ARRAY_TASK_STEP:-1} != 1 ]]; then
    echo "shard.sbatch: --array with a step: use a contiguous range (--array=0-$((count - 1)))" \
      "or set GRASPSCOPE_SHARDS=N" >&2
    exit 2
  fi
fi
if ((index < 0 || index >= count)); then
  echo "shard.sbatch: array task $SLURM_ARRAY_TASK_ID is no shard of $count" >&2
  exit 2
fi
if (($# < 1)); then
  echo "shard.sbatch: give the verb and its arguments: sbatch --array=0-9 shard.sbatch eval ..." >&2
  exit 2
fi
echo "graspscope shard $index/$count on $(hostname): $*"
exec "${GRASPSCOPE:-graspscope}" "$@" --shard "$index/$count"
