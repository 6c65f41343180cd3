#!/usr/bin/env bash
# The distributed path for real: starts a one-node Slurm cluster (munged, slurmctld, slurmd) in
# a temporary directory, runs a 2-task sweep under `srun --mpi=pmix`, checks that both ranks ran
# runs and that the table is complete, and stops what it started (on every exit).
# Usage: srun_sweep.sh SERL_BINARY. Exit 77 (CTest's "skipped") when not root: slurmd must be.
set -euo pipefail
serl="$1"
if [ "$(id -u)" -ne 0 ]; then
  echo "srun_sweep: slurmd runs as root; skipped"
  exit 77
fi
for tool in munged mungekey slurmctld slurmd srun sinfo; do
  command -v "$tool" >/dev/null || { echo "srun_sweep: $tool missing (bash scripts/setup.sh)"; exit 1; }
done

work="$(mktemp -d /tmp/serl_slurm.XXXXXX)"
daemons=()
stop() {
  local status=$?
  for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemons[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [ "$status" -ne 0 ]; then
    for log in "$work"/*.log; do echo "--- $log"; tail -n 20 "$log"; done
  fi
  rm -rf "$work"
}
trap stop EXIT

host="$(hostname -s)"
# Ports of their own, so that a Slurm already on the machine is left alone.
port=$((20000 + RANDOM % 20000))
mkdir -p "$work/state" "$work/spool"
mungekey --create --keyfile="$work/munge.key"
munged --foreground --force --key-file="$work/munge.key" --socket="$work/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge.seed" \
  > "$work/munged.out.log" 2>&1 &
daemons+=($!)

export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=serltest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=pmix
SchedulerType=sched/builtin
SelectType=select/cons_tres
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=serltest Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE
CONF
for _ in $(seq 50); do [ -S "$work/munge.socket" ] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" > "$work/slurmctld.out.log" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/slurmd.out.log" 2>&1 &
daemons+=($!)
state=""
for _ in $(seq 60); do
  state="$(sinfo -h -o %t 2>/dev/null || true)"
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || { echo "srun_sweep: the node never became idle (sinfo: '$state')"; exit 1; }

# Two presets x two seeds of a few kinematic episodes.
cat > "$work/goals.csv" <<GOALS
x,y,theta
0.5,0.2,0.3
-0.4,0.6,-1.0
GOALS
cat > "$work/small.yaml" <<SMALL
sim: kinematic
env:
  max_steps: 100
td3:
  actor_hidden: [32, 32]
  critic_hidden: [32, 32]
curriculum:
  evaluation_goals: 2
training:
  learning_starts: 100
  test_goals: $work/goals.csv
SMALL
cat > "$work/sweep.yaml" <<SWEEP
seeds: [1, 2]
episodes: 3
runs:
  ours: {preset: ours, config: $work/small.yaml}
  bl: {preset: bl, config: $work/small.yaml}
SWEEP
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
srun --mpi=pmix -n 2 --oversubscribe "$serl" sweep "$work/sweep.yaml" --out "$work/out" \
  > "$work/srun.log" 2>&1 || { echo "srun_sweep: srun failed"; cat "$work/srun.log"; exit 1; }

fail() { echo "srun_sweep: $*"; cat "$work/srun.log"; exit 1; }
csv="$work/out/sweep.csv"
[ -f "$csv" ] || fail "no sweep.csv"
rows=$(($(wc -l < "$csv") - 1))
[ "$rows" -eq 4 ] || fail "sweep.csv holds $rows runs, expected 4"
header="$(head -n 1 "$csv")"
column() { tr ',' '\n' <<< "$header" | grep -nx "$1" | cut -d: -f1; }
rank_col="$(column rank)"
exit_col="$(column exit_code)"
ranks="$(tail -n +2 "$csv" | cut -d, -f"$rank_col" | sort -u | tr '\n' ' ')"
[ "$ranks" = "0 1 " ] || fail "runs by ranks '$ranks', expected both 0 and 1"
codes="$(tail -n +2 "$csv" | cut -d, -f"$exit_col" | sort -u | tr '\n' ' ')"
[ "$codes" = "0 " ] || fail "exit codes '$codes'"
for run in ours_s1 ours_s2 bl_s1 bl_s2; do
  [ -f "$work/out/$run/summary.json" ] || fail "$run has no summary.json"
done
grep -q "(2/2)" "$work/out/table.txt" || fail "table.txt is incomplete: $(cat "$work/out/table.txt")"
echo "srun_sweep: 4 runs on ranks $ranks under srun --mpi=pmix -n 2; table complete"
