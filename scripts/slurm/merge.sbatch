#!/usr/bin/env bash
# The merge of a sharded gvdx sweep, in place (submit.sh makes it wait for every shard with
# --dependency=afterok):
#   sbatch merge.sbatch bench|soak OUT
# Exit 1 names a missing shard or a failed run on stderr; the reports of the rest are written.
#SBATCH --job-name=gvdx-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=gvdx-merge-%j.out
set -u
kind=${1:?bench or soak} out=${2:?output folder}
exec "${GVDX:-gvdx}" "$kind" merge "$out" "$out" --quiet
