#!/usr/bin/env bash
# A sharded bench and soak on a real Slurm: installs slurm-wlm and munge from Debian when they
# are missing (as root), starts a one-node cluster on localhost with a configuration written to
# a temporary folder (munged as the munge user; slurmctld -D and slurmd -D by hand, no systemd),
# submits through submit.sh a bench of 2 maps x 2 methods x 2 starts as 4 array tasks plus its
# merge, and a soak of 8 runs as 3 tasks plus its merge, waits for them, and checks that the
# merges equal the unsharded bench and soak (tests/bench/compare_*.py). Every daemon it started
# is stopped by its process id on exit.
# usage: scripts/slurm/test.sh path/to/gvdx
set -u
here=$(cd "$(dirname "$0")" && pwd)
gvdx=$(realpath "${1:?usage: test.sh path/to/gvdx}")
fail() { echo "FAIL: $*" >&2; [ -d "${T:-}" ] && tail -n 20 "$T"/*.out >&2; exit 1; }
[ "$(id -u)" = 0 ] || fail "test.sh runs daemons as root and the munge user: run it as root"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
   ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  { apt-get update -q && apt-get install -y -q --no-install-recommends slurm-wlm munge; } >/dev/null ||
    fail "cannot install slurm-wlm and munge"
fi

T=$(mktemp -d)
pids=()
stop() {  # the daemons this script started, last first, each by its pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$T"
}
trap stop EXIT
chmod 755 "$T"  # the munge user and the clients reach its socket through it
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/work"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$T/munge" && chmod 755 "$T/munge" && chmod 600 "$T/munge/munge.key"
socket="$T/munge/munge.socket"
setpriv --reuid=munge --regid=munge --init-groups munged --foreground --socket="$socket" \
  --key-file="$T/munge/munge.key" --log-file="$T/munge/munged.log" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/munged.seed" >"$T/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || { cat "$T/munged.out"; fail "munged did not start"; }

# Two free ports, so that the test cluster does not meet another one on this host.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
export SLURM_CONF="$T/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=gvdxtest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i >"$T/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost >"$T/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 120); do
  state=$(sinfo -h -n localhost -o %t 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node is not idle: '$state'"

cd "$T/work"
export GVDX="$gvdx"
bench=(--envs env-1,env-2 --methods gvd,nearest --trials 2 --deterministic --planning-pairs 2)
soak=(--maps 2 --seed 3 --max-side 14 --methods nearest,gvd --sensors ideal,paper
      --time-cap-base 20 --time-cap-per-m2 0.0137)
"$gvdx" bench "${bench[@]}" --jobs 2 --quiet --out whole-bench || fail "the unsharded bench"
"$gvdx" soak "${soak[@]}" --jobs 2 --quiet --out whole-soak >/dev/null
[ $? -le 1 ] || fail "the unsharded soak"
jobs_bench=$("$here/submit.sh" bench 4 sweep-bench "${bench[@]}") || fail "submit.sh bench"
jobs_soak=$("$here/submit.sh" soak 3 sweep-soak "${soak[@]}") || fail "submit.sh soak"
echo "$jobs_bench"; echo "$jobs_soak"
merges=("${jobs_bench##* }" "${jobs_soak##* }")
for _ in $(seq 600); do  # 5 minutes
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -o %i)" ] || { squeue; fail "jobs still queued after 5 minutes"; }
for job in "${merges[@]}"; do
  state=$(scontrol show job "$job" | grep -o 'JobState=[A-Z_]*')
  [ "$state" = JobState=COMPLETED ] ||
    { cat sweep-*/slurm-*.out; fail "merge job $job: $state"; }
done
python3 "$here/../../tests/bench/compare_bench.py" whole-bench sweep-bench ||
  fail "the bench merged on Slurm differs from the unsharded bench"
python3 "$here/../../tests/bench/compare_soak.py" whole-soak sweep-soak ||
  fail "the soak merged on Slurm differs from the unsharded soak"
n=$(ls sweep-bench/shard-*-of-4.json | wc -l)
[ "$n" = 4 ] || fail "$n bench shard records, want 4"
echo "Slurm: 4 bench shards and 3 soak shards merged equal the unsharded bench and soak"
