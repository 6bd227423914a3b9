#!/usr/bin/env bash
# graspscope: tests/cluster/slurm_local_test.sh — the Slurm job scripts on a real one-node
# Slurm (Debian's slurm-wlm and munge, started here as root and stopped on exit): a 3-task
# synth array and a 3-task report array, each followed by its dependent merge job
# (deploy/slurm/submit.sh), give exactly the files of unsharded runs; so does one report shard
# resubmitted alone.
#   slurm_local_test.sh BUILD/bin/graspscope WORK_DIR
# Exit 77 (CTest: skipped) when not root or when Slurm/munge are not installed
# (scripts/setup.sh installs them).
set -euo pipefail
GS=$(realpath "$1")
T=$(realpath -m "$2")
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
source "$here/cluster_fixture.sh"
source "$here/local_slurm.sh"

if [[ $(id -u) != 0 ]]; then
  echo "SKIP: starting slurmctld, slurmd and munged needs root"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v $tool >/dev/null; then
    echo "SKIP: $tool is missing (apt-get install slurm-wlm munge; scripts/setup.sh does)"
    exit 77
  fi
done
rm -rf "$T"
mkdir -p "$T"
trap stop_local_slurm EXIT
start_local_slurm "$T/slurm" || fail "the local Slurm cluster did not start"
export GRASPSCOPE=$GS
export SBATCH_ARGS="--chdir=$T/slurm/jobs"

# submit_and_wait N TARGET VERB ARGS...: deploy/slurm/submit.sh, then waits for both jobs.
submit_and_wait() {
  local out ids
  out=$("$repo/deploy/slurm/submit.sh" "$@") || fail "submit.sh $*"
  echo "$out"
  ids=$(grep -o 'job [0-9]*' <<<"$out" | awk '{print $2}')
  # shellcheck disable=SC2086
  wait_for_jobs 600 $ids || fail "the jobs did not finish"
  # A task that failed leaves the merge job cancelled (afterok); its output says why.
  if grep -l "graspscope: error\|internal error\|shard.sbatch:" "$T/slurm/jobs"/*.out >/dev/null 2>&1; then
    tail -5 "$T/slurm/jobs"/*.out >&2
    fail "a Slurm task reported an error"
  fi
}

echo "synth: a 3-task array and its merge job, against an unsharded run"
"$GS" -q synth --out "$T/ds" "${SYNTH_FLAGS[@]}"
submit_and_wait 3 "$T/ds_slurm" synth --out "$T/ds_slurm" "${SYNTH_FLAGS[@]}"
[[ -e $T/ds_slurm/splits.json ]] || fail "the synth merge job did not run"
same "$T/ds" "$T/ds_slurm"

echo "report: a 3-task array and its merge job, against an unsharded run"
make_dump "$T/ds" "$T/dump"
REPORT=(report "$T/ds" --dump "$T/dump" --camera kinect --width 160)
"$GS" -q "${REPORT[@]}" -o "$T/report_full" >/dev/null
submit_and_wait 3 "$T/report_slurm" "${REPORT[@]}" -o "$T/report_slurm"
[[ -e $T/report_slurm/index.html ]] || fail "the report merge job did not run"
same "$T/report_full" "$T/report_slurm"

echo "report: shard 1 lost and resubmitted alone (GRASPSCOPE_SHARDS=3, --array=1), merged again"
rm "$T/report_slurm/shards/shard-1-of-3.json" "$T/report_slurm/index.html"
rerun=$(GRASPSCOPE_SHARDS=3 sbatch --parsable $SBATCH_ARGS --array=1 \
  "$repo/deploy/slurm/shard.sbatch" "${REPORT[@]}" -o "$T/report_slurm")
merge=$(sbatch --parsable $SBATCH_ARGS --dependency=afterok:"${rerun%%;*}" \
  "$repo/deploy/slurm/merge.sbatch" "$T/report_slurm")
wait_for_jobs 600 "${rerun%%;*}" "${merge%%;*}" || fail "the rerun did not finish"
[[ -e $T/report_slurm/index.html ]] || fail "the merge after the rerun did not run"
same "$T/report_full" "$T/report_slurm"
ls "$T/slurm/jobs"
echo "PASS"
