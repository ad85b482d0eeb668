#!/usr/bin/env bash
# Submits a sharded gvdx sweep to Slurm: an array job of N shards and a merge that runs when
# every shard has ended well (afterok). Prints the two job ids.
#   scripts/slurm/submit.sh bench|soak N OUT [gvdx bench|soak options...]
# Environment: GVDX, the gvdx binary every node runs (default: gvdx on PATH);
# GVDX_THROTTLE, at most this many shards at once (sbatch's --array=...%T); GVDX_CPUS, threads
# per shard (--cpus-per-task, default 1); SBATCH_PARTITION and the other SBATCH_* variables of
# sbatch(1) as usual. Rerun failed shards with
#   sbatch --array=K1,K2 scripts/slurm/bench.sbatch N OUT [the same options]   (or soak.sbatch)
# and then the merge (sbatch scripts/slurm/merge.sbatch bench|soak OUT).
set -eu
usage() { echo "usage: submit.sh bench|soak N OUT [gvdx options...]" >&2; exit 2; }
[ $# -ge 3 ] || usage
kind=$1 shards=$2 out=$3
shift 3
case "$kind" in bench | soak) ;; *) usage ;; esac
case "$shards" in '' | *[!0-9]*) usage ;; esac
[ "$shards" -ge 1 ] || usage
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
array="0-$((shards - 1))${GVDX_THROTTLE:+%$GVDX_THROTTLE}"
shard_job=$(sbatch --parsable --array="$array" --cpus-per-task="${GVDX_CPUS:-1}" \
  --output="$out/slurm-shard-%A_%a.out" "$here/$kind.sbatch" "$shards" "$out" "$@")
merge_job=$(sbatch --parsable --dependency="afterok:${shard_job%%;*}" \
  --output="$out/slurm-merge-%j.out" "$here/merge.sbatch" "$kind" "$out")
echo "shards: job ${shard_job%%;*} (array $array), merge: job $merge_job"
