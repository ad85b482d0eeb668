#!/usr/bin/env bash
# One shard of a gvdx bench sweep, as a task of a Slurm array job (submit.sh submits it):
#   sbatch --array=0-(N-1) bench.sbatch N OUT [gvdx bench options...]
# Task K runs `gvdx bench --shard K/N --out OUT --jobs CPUS options...`; all shards write
# into OUT (their files are disjoint) and merge.sbatch merges OUT in place. GVDX names the gvdx
# binary (default: gvdx on PATH).
#SBATCH --job-name=gvdx-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=gvdx-bench-%A_%a.out
set -u
kind=bench shards=${1:?number of shards} out=${2:?output folder}
shift 2
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "$kind.sbatch: not an array task (sbatch --array)" >&2; exit 2; }
"${GVDX:-gvdx}" "$kind" "$@" --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$out" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
rc=$?
# 1 is a result, not a failed task: a run that errored is in the shard's record, and the
# merge names it. Only a shard without a record fails the task.
[ "$rc" = 1 ] && exit 0
exit "$rc"
