#!/usr/bin/env bash
# One shard of a gvdx soak sweep, as a task of a Slurm array job (submit.sh submits it):
#   sbatch --array=0-(N-1) soak.sbatch N OUT [gvdx soak options...]
# Task K runs `gvdx soak --shard K/N --out OUT --jobs CPUS options...`; all shards write
# into OUT (their files are disjoint) and merge.sbatch merges OUT in place. GVDX names the gvdx
# binary (default: gvdx on PATH).
#SBATCH --job-name=gvdx-soak
#SBATCH --cpus-per-task=1
#SBATCH --output=gvdx-soak-%A_%a.out
set -u
kind=soak shards=${1:?number of shards} out=${2:?output folder}
shift 2
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "$kind.sbatch: not an array task (sbatch --array)" >&2; exit 2; }
"${GVDX:-gvdx}" "$kind" "$@" --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$out" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
rc=$?
# 1 is a result, not a failed task: a run that crashed or collided is in the shard's record,
# and the merge names it. Only a shard without a record fails the task.
[ "$rc" = 1 ] && exit 0
exit "$rc"
