#!/usr/bin/env bash
# graspscope: deploy/slurm/submit.sh — a sharded batch job and its dependent merge in one go.
#
#   deploy/slurm/submit.sh N MERGE_TARGET VERB ARGS...
#   deploy/slurm/submit.sh 100 out/gsnet.json eval /data/graspnet --dump dump -o out/gsnet.json
#   deploy/slurm/submit.sh 50 /data/graspnet graspness /data/graspnet --camera kinect
#
# MERGE_TARGET "-" submits no merge (graspness, detect and render write per-frame files only;
# the shards' union already is the unsharded output). Extra sbatch options go in SBATCH_ARGS
# (e.g. SBATCH_ARGS="--partition=cpu --time=02:00:00"). Prints the array and merge job ids.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if (($# < 3)); then
  sed -n 4,11p "$0" >&2
  exit 2
fi
n=$1 target=$2
shift 2
# shellcheck disable=SC2086
array=$(GRASPSCOPE_SHARDS=$n sbatch --parsable ${SBATCH_ARGS:-} --array=0-$((n - 1)) \
  "$here/shard.sbatch" "$@")
array=${array%%;*}
echo "array job $array: $n shards of graspscope $1"
if [[ $target != - ]]; then
  # shellcheck disable=SC2086
  merge=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
    "$here/merge.sbatch" "$target")
  echo "merge job ${merge%%;*}: graspscope merge $target once every shard succeeded"
fi
