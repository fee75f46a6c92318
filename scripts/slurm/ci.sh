#!/usr/bin/env bash
# The README's cluster commands on a real one-node Slurm started here, in a
# temporary folder (its slurm.conf, munge key, sockets, state and logs; nothing
# in /etc). Checks that
#   1. a 4-task array of sweep.sbatch, merged by merge.sbatch, gives the bytes of
#      sweep.csv and sweep.json of the same sweep run unsharded;
#   2. a failing task (its shard folder is a file) makes the array's exit
#      status 2 and the merge refuse with exit 2, naming the missing shard;
#   3. resubmitting only that task, then the merge, gives the same bytes.
# Stops exactly the daemons it started (by PID), whatever happens. Needs root
# (slurmd runs jobs as their user; munged and slurmd are started as root);
# without root it says so and skips. Installs slurm-wlm and munge when missing.
# CARTPOLE names the binary (default build/cartpole: build it first).
set -euo pipefail
cd "$(dirname "$0")/../.."

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm stage skipped: starting slurmd, slurmctld and munged needs root (run: sudo bash scripts/slurm/ci.sh)" >&2
  exit 0
fi
missing=()
for p in slurm-wlm munge; do
  [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
cartpole="${CARTPOLE:-build/cartpole}"
if [ ! -x "$cartpole" ]; then
  echo "slurm stage: $cartpole not found: build it first (bash scripts/build.sh)" >&2
  exit 1
fi
export CARTPOLE="$cartpole"

start=$(date +%s)
tmp=$(mktemp -d /tmp/cartpole-slurm.XXXXXX)
# munged refuses a socket whose folders are not searchable by everyone.
chmod 711 "$tmp"
waiter=      # PID of an sbatch --wait in the background
daemons=()  # PIDs of the daemons started here, in start order
stop_daemons() {
  local i pid
  # Jobs first (every job of this private cluster is this script's), then the
  # sbatch still waiting on one, then the daemons, newest first.
  if [ "${#daemons[@]}" -eq 3 ]; then scancel --quiet --user=root 2>/dev/null || true; fi
  if [ -n "$waiter" ]; then kill "$waiter" 2>/dev/null || true; fi
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
    pid=${daemons[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid" 2>/dev/null || true; fi
    wait "$pid" 2>/dev/null || true
  done
  rm -rf "$tmp"
}
show_logs() {
  for f in "$tmp"/*.log "$tmp"/logs/*; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
  done >&2
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM
fail() {
  echo "slurm stage FAILED: $*" >&2
  show_logs
  exit 1
}

# Two free TCP ports for slurmctld and slurmd (a system Slurm may hold 6817/6818).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
while :; do
  ctld_port=$((20000 + RANDOM % 20000))
  slurmd_port=$((ctld_port + 1))
  port_free "$ctld_port" && port_free "$slurmd_port" && break
done

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/logs"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 600 "$tmp/munge/munge.key"
host=$(hostname -s)
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=cartpoleci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/socket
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
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

# Each daemon in the foreground of a background job: $! is the daemon itself.
munged --foreground --socket="$tmp/munge/socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/seed" --log-file="$tmp/munged.log" \
  >>"$tmp/munged.log" 2>&1 &
daemons+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge/socket" ] && break; sleep 0.2; done
[ -S "$tmp/munge/socket" ] || fail "munged did not create its socket"
slurmctld -D -c -f "$SLURM_CONF" >>"$tmp/slurmctld.log" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" >>"$tmp/slurmd.log" 2>&1 &
daemons+=($!)
for _ in $(seq 200); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = "idle" ] && break
  sleep 0.3
done
[ "$(sinfo -h -o %t 2>/dev/null)" = "idle" ] || fail "the node did not come up idle"
echo "slurm: munged, slurmctld, slurmd up (PIDs ${daemons[*]}) in $(($(date +%s) - start)) s"

scenario=assets/scenarios/lab.toml
sweep=(--controllers aftsmc-do,lqr --grid initial.theta=-0.3:0.3:4
  --random truth.pole_mass='uniform(0.08,0.14)' --samples 3 --seed 5 --set sim.duration=3)
"$cartpole" sweep "$scenario" "${sweep[@]}" --no-plots --out "$tmp/whole" >/dev/null

# The array with --wait in the background (its exit status is the highest of
# its tasks'), the merge with --wait once the array's id is known; sets
# array_rc and merge_rc. Arguments: the output folder, then sbatch's options.
run_array_and_merge() {
  local out=$1 idfile="$tmp/array.id" array
  shift
  : >"$idfile"
  sbatch --wait --parsable --output="$tmp/logs/%x-%A_%a.out" "$@" \
    scripts/slurm/sweep.sbatch 4 "$out" "$scenario" "${sweep[@]}" >"$idfile" &
  waiter=$!
  for _ in $(seq 300); do [ -s "$idfile" ] && break; sleep 0.1; done
  array=$(cat "$idfile")
  [ -n "$array" ] || fail "sbatch printed no job id"
  merge_rc=0
  sbatch --wait --quiet --output="$tmp/logs/%x-%j.out" --dependency="afterany:$array" \
    scripts/slurm/merge.sbatch "$out" --no-plots || merge_rc=$?
  array_rc=0
  wait "$waiter" || array_rc=$?
  waiter=
}
same_bytes() {
  cmp "$tmp/whole/sweep.csv" "$1/sweep.csv" && cmp "$tmp/whole/sweep.json" "$1/sweep.json"
}

out=$tmp/sweeps/lab
run_array_and_merge "$out" --array=1-4
[ "$array_rc" = 0 ] && [ "$merge_rc" = 0 ] || fail "array exit $array_rc, merge exit $merge_rc (expected 0, 0)"
same_bytes "$out/merged" || fail "the merged sweep differs from the unsharded one"
for f in sweep.csv sweep.json; do
  echo "slurm: 4-task array + merge = unsharded sweep: $f $(wc -c <"$out/merged/$f") bytes, identical (cmp)," \
    "sha256 $(sha256sum <"$out/merged/$f" | cut -c1-16)"
done

# Task 3 fails: its shard folder is a file.
out=$tmp/sweeps/failed
mkdir -p "$out"
: >"$out/shard-3"
run_array_and_merge "$out" --array=1-4
[ "$array_rc" = 2 ] || fail "array exit $array_rc with a failed task (expected 2)"
[ "$merge_rc" = 2 ] || fail "merge exit $merge_rc with a missing shard (expected 2)"
grep -q "merge: shard 3/4 is missing" "$tmp"/logs/cartpole-merge-*.out ||
  fail "the merge's log does not name shard 3/4"
[ ! -e "$out/merged" ] || fail "the refused merge left $out/merged"
echo "slurm: task 3 failed: array exit 2, merge exit 2: $(grep -h "merge: shard" "$tmp"/logs/cartpole-merge-*.out)"
rm "$out/shard-3"
rm "$tmp"/logs/cartpole-merge-*.out
run_array_and_merge "$out" --array=3
[ "$array_rc" = 0 ] && [ "$merge_rc" = 0 ] || fail "rerun of task 3: array exit $array_rc, merge exit $merge_rc"
same_bytes "$out/merged" || fail "the merge after rerunning task 3 differs from the unsharded sweep"
echo "slurm: task 3 rerun alone, merged: identical to the unsharded sweep"
echo "slurm stage passed in $(($(date +%s) - start)) s"
