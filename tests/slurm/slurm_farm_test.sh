#!/usr/bin/env bash
# The Slurm farm end to end (ctest label: slurm): brings up a real single-node Slurm on this
# machine — munged with its own key, socket and pid file, slurmctld and slurmd with a generated
# slurm.conf, all under a temporary directory (SLURM_CONF points the commands at it) — runs
# scripts/slurm/tessera-farm.sh with 4 array tasks on a small scene, one task failing once
# (TESSERA_FARM_FAIL_ONCE), checks that the retry job resubmitted it and that the merged EXR is
# bit-identical to a local `tessera render`, for a sample split and a region split; then stops
# every daemon and removes the directory (also on failure: trap). Needs root (slurmd runs jobs
# as their user) and the Debian packages slurm-wlm and munge (scripts/install-deps.sh); exits 77
# (skipped) without them or if the daemons cannot start here, saying why.
#   tests/slurm/slurm_farm_test.sh TESSERA_BINARY
set -euo pipefail

tessera=$(realpath "${1:?usage: slurm_farm_test.sh TESSERA_BINARY}")
root=$(cd "$(dirname "$0")/../.." && pwd)
skip() { echo "SKIPPED: $*"; exit 77; }

[ "$(id -u)" = 0 ] || skip "needs root (slurmd starts the jobs; munged and slurmd as root)"
for c in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$c" >/dev/null || skip "$c not found: install slurm-wlm and munge"
done

tmp=$(mktemp -d /tmp/tessera-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  local status=$?
  if [ -n "${SLURM_CONF:-}" ]; then scancel --quiet --user=root 2>/dev/null || true; fi
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    for f in "$tmp"/*.log "$tmp"/farm*/*.log; do
      [ -f "$f" ] && { echo "--- $f"; tail -n 30 "$f"; }
    done
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT

# munge: a fresh key, its own socket, pid, log and seed files.
mkdir -m 700 "$tmp/munge"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/munged.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || skip "munged did not start: $(tail -n 3 "$tmp/munged.out.log" "$tmp/munged.log" 2>/dev/null | tr '\n' ' ')"

# slurm.conf for one node with 2 CPUs, no cgroups, no accounting; ports away from the defaults.
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=tessera-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
PlugStackConfig=$tmp/plugstack.conf
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=600
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
: >"$tmp/plugstack.conf"
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -i >"$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N localhost >"$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 60); do
  if sinfo -h -N -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then up=1; break; fi
  sleep 0.5
done
if [ "$up" != 1 ]; then
  skip "slurmctld/slurmd did not bring the node up: $(tail -n 2 "$tmp/slurmctld.log" "$tmp/slurmd.log" "$tmp"/*.out.log 2>/dev/null | tr '\n' ' ')"
fi
echo "slurm up: $(sinfo -h -N -o '%N %t %c CPUs')"

# A small scene, rendered locally once, and on the farm split two ways.
scene=$root/scenes/cornell-box.json
args=(--resolution 48x32 --seed 5)
"$tessera" render "$scene" --spp 32 "${args[@]}" -o "$tmp/local.exr" -q

farm() {  # $1 = split, $2 = work dir name; more env from the caller
  timeout 150 "$root/scripts/slurm/tessera-farm.sh" "$scene" --jobs 4 --spp 32 --split "$1" \
    --tessera "$tessera" -o "$tmp/$2.exr" --work "$tmp/$2" --wait -- "${args[@]}"
}

TESSERA_FARM_FAIL_ONCE=2 farm samples farm-samples
grep -q "injected failure" "$tmp/farm-samples/task-2.log" || { echo "FAIL: no injected failure"; exit 1; }
grep -q "resubmitting tasks 2" "$tmp/farm-samples/retry.log" || { echo "FAIL: task 2 not resubmitted"; exit 1; }
cmp "$tmp/farm-samples.exr" "$tmp/local.exr" || { echo "FAIL: sample split differs from the local render"; exit 1; }
echo "ok: sample split, task 2 failed once and was resubmitted, merged EXR bit-identical"

farm regions farm-regions
cmp "$tmp/farm-regions.exr" "$tmp/local.exr" || { echo "FAIL: region split differs from the local render"; exit 1; }
echo "ok: region split merged EXR bit-identical"
echo "PASSED"
