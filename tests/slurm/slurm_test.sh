#!/usr/bin/env bash
# `nefbm submit` against a real Slurm: brings up a one-node cluster (munged,
# slurmctld, slurmd from Debian's slurm-wlm and munge, all on 127.0.0.1 with
# their files in a temporary folder, MaxArraySize 3), submits tests/slurm/job.yaml
# as 5 shards (two arrays, one shard at a time on its 2 CPUs) and one merge after
# both, and checks that the merged image is bit-identical to a local
# unsharded run; then submits it as 3 shards into an empty cache, requeues one shard
# mid-run (scontrol requeue: Slurm kills it and runs it again) and checks that
# the requeued shard resumed from its checkpoints and the image is still
# identical.
#
#   tests/slurm/slurm_test.sh NEFBM_BINARY SOURCE_DIR
#
# Exit 0 passed, 1 failed, 77 skipped (not root, Slurm or munge not
# installed, the daemons do not start): CTest's SKIP_RETURN_CODE. Every wait is
# bounded, and every daemon and job it started is stopped on exit.
# NEFBM_SLURM_TEST_KEEP=1 keeps the temporary folder for a look.
set -euo pipefail

nefbm=${1:?usage: slurm_test.sh NEFBM_BINARY SOURCE_DIR}
src=${2:?usage: slurm_test.sh NEFBM_BINARY SOURCE_DIR}
job=$src/tests/slurm/job.yaml
t_start=$SECONDS

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
note() { echo "[$((SECONDS - t_start)) s] $*"; }

[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs jobs as their user; the test starts its own daemons)"
for c in munged munge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$c" >/dev/null || skip "$c not found: install Debian's slurm-wlm and munge (tests/run does)"
done

work=$(mktemp -d /tmp/nefbm_slurm.XXXXXX)
chmod 755 "$work"  # munged wants every folder above its socket searchable by all
daemon_pids=()
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    timeout 10 scancel --user=root >/dev/null 2>&1 || true
    for _ in $(seq 50); do  # at most 10 s for the jobs to go
      [ -z "$(timeout 5 squeue -h 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  local i
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; i--)); do kill "${daemon_pids[i]}" 2>/dev/null || true; done
  for _ in $(seq 50); do
    local alive=0 p
    for p in "${daemon_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.2
  done
  for p in "${daemon_pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  # What the jobs left running (slurmstepd, nefbm): the processes working in the test's folder.
  for p in /proc/[0-9]*; do
    [[ "$(readlink "$p/cwd" 2>/dev/null)" == "$work"* ]] && kill -9 "${p#/proc/}" 2>/dev/null || true
  done
  if [ "${NEFBM_SLURM_TEST_KEEP:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
  echo "slurm_test: $((SECONDS - t_start)) s"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM
# A watchdog below CTest's TIMEOUT (600 s), so the trap still stops the daemons.
(
  sleep 540 &
  trap 'kill $! 2>/dev/null; exit 0' TERM
  wait $!
  echo "FAIL: watchdog: the test took over 540 s"
  kill -TERM $$
) &
watchdog=$!
daemon_pids+=("$watchdog")

# Two free TCP ports on 127.0.0.1 for slurmctld and slurmd.
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 40000))
    # Free when nothing answers a connection to it.
    if [ "$p" != "${1:-}" ] && ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  return 1
}
ctld_port=$(free_port) || skip "no free port"
d_port=$(free_port "$ctld_port") || skip "no free port"
host=$(hostname -s)

mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log"
chmod 755 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
sock=$work/munge/munge.socket
munged -F --key-file="$work/munge/munge.key" --socket="$sock" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" >"$work/log/munged.out" 2>&1 &
daemon_pids+=($!)
for _ in $(seq 50); do [ -S "$sock" ] && break; sleep 0.2; done
munge -S "$sock" -n </dev/null | unmunge -S "$sock" >/dev/null 2>&1 ||
  skip "munged did not start: $(tail -n 3 "$work/munge/munged.log" "$work/log/munged.out" 2>/dev/null)"

export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=nefbmtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
ReturnToService=2
SlurmctldPidFile=$work/state/slurmctld.pid
SlurmdPidFile=$work/state/slurmd.pid
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=2048 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
MaxArraySize=3
EOF
slurmctld -D -i -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
daemon_pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
daemon_pids+=($!)
up=0
for _ in $(seq 100); do  # at most 20 s for the node to be idle
  [ "$(timeout 5 sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ] && { up=1; break; }
  sleep 0.2
done
[ $up -eq 1 ] || skip "slurmctld/slurmd did not come up: $(tail -n 5 "$work/log/slurmctld.log" "$work/log/slurmd.log" "$work/log/"*.out 2>/dev/null)"
note "Slurm up: $host, slurmctld on 127.0.0.1:$ctld_port, slurmd on :$d_port"

# The reference: a local, unsharded run.
timeout 300 "$nefbm" --results "$work/local" run "$job" --run-id ref --threads 2 >"$work/log/local.log" 2>&1 ||
  { cat "$work/log/local.log"; fail "the local run failed"; }
ref=$work/local/slurm-test/ref
note "local run done"

# submit RESULTS RUN_ID SHARDS [ARGS...]: submits the job as one-CPU shards;
# sets array (the array job ids, comma-separated) and merge.
submit() {
  local out results=$1 id=$2 shards=$3
  shift 3
  out=$(timeout 60 "$nefbm" --results "$results" submit "$job" --shards "$shards" --run-id "$id" --cpus-per-task 1 \
        --time 10:00 "$@") || fail "nefbm submit failed: $out"
  echo "$out"
  array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$out" | paste -sd,)
  merge=$(sed -n 's/^merge job \([0-9]*\):.*/\1/p' <<<"$out")
  [ -n "$array" ] && [ -n "$merge" ] || fail "no job ids in: $out"
}

# wait_done SECONDS: until the array and the merge have left the queue.
wait_done() {
  local deadline=$((SECONDS + $1))
  while [ -n "$(timeout 5 squeue -h -j "$array,$merge" 2>/dev/null)" ]; do
    [ $SECONDS -lt $deadline ] || { squeue -j "$array,$merge"; fail "jobs $array, $merge still queued after $1 s"; }
    sleep 0.5
  done
}

# same_images RUN_DIR: every image of the reference, byte for byte.
same_images() {
  local n=0 f
  while IFS= read -r f; do
    cmp "$ref/$f" "$1/$f" || fail "$1/$f differs from the local run's"
    n=$((n + 1))
  done < <(cd "$ref" && find . -name image.exr | sort)
  [ $n -ge 1 ] || fail "the local run made no image"
  note "$n image(s) bit-identical to the local run"
}

show_logs() { tail -n 20 "$1"/slurm/*.log 2>/dev/null || true; }

# 1. Five shards past MaxArraySize 3: two arrays, one merge; --max-running 1 where the node has room for 2.
submit "$work/cluster" a 5 --max-running 1
[ "$(tr -cd , <<<"$array" | wc -c)" -eq 1 ] || fail "5 shards under MaxArraySize 3 should be 2 arrays, got $array"
max_running=0
deadline=$((SECONDS + 180))
while [ -n "$(timeout 5 squeue -h -j "$array,$merge" 2>/dev/null)" ]; do
  [ $SECONDS -lt $deadline ] || { squeue -j "$array,$merge"; fail "jobs $array, $merge still queued after 180 s"; }
  n=$(timeout 5 squeue -h -r -j "$array" -t RUNNING 2>/dev/null | wc -l)
  [ "$n" -gt "$max_running" ] && max_running=$n
  sleep 0.2
done
[ "$max_running" -le 1 ] || fail "$max_running shards ran at once under --max-running 1"
run=$work/cluster/slurm-test/a
for i in 0 1 2 3 4; do
  grep -q "^nefbm shard $i/5: " "$run/slurm/shard-$i.log" || { show_logs "$run"; fail "shard $i/5 did not run"; }
done
[ -f "$run/manifest.json" ] || { show_logs "$run"; fail "no merged manifest: the merge did not run"; }
status=$(timeout 60 "$nefbm" status "$run" --json)
grep -q '"merged":{"file":"manifest.json","ok":true' <<<"$status" || { show_logs "$run"; fail "status: $status"; }
same_images "$run"
note "sharded run through Slurm done (two arrays, at most $max_running shards at once)"

# 2. Again into an empty cache; requeue shard 1 once it has finished some, not all, of its tiles.
submit "$work/cluster2" b 3
run=$work/cluster2/slurm-test/b
caught=0
deadline=$((SECONDS + 120))
while [ $SECONDS -lt $deadline ]; do
  s=$(timeout 60 "$nefbm" status "$run" --json 2>/dev/null || true)
  shard1=$(grep -o '"index":1,"tiles_done":[0-9]*,"tiles_planned":[0-9]*' <<<"$s" || true)
  done1=$(sed 's/.*"tiles_done":\([0-9]*\).*/\1/' <<<"$shard1")
  planned1=$(sed 's/.*"tiles_planned":\([0-9]*\).*/\1/' <<<"$shard1")
  if [ -n "$shard1" ] && [ "$done1" -ge 2 ] && [ "$done1" -lt "$planned1" ]; then
    scontrol requeue "${array}_1"
    caught=1
    note "requeued shard 1 at $done1/$planned1 tile groups"
    break
  fi
  [ -n "$shard1" ] && [ "$done1" -ge 1 ] && [ "$done1" -eq "$planned1" ] && break  # missed it
  sleep 0.1
done
[ $caught -eq 1 ] || { show_logs "$run"; fail "shard 1 was never caught mid-run (last status: $s): make tests/slurm/job.yaml longer"; }
# Slurm holds a requeued job for 2 minutes (Reason=BeginTime); let it start now.
for _ in $(seq 100); do  # at most 20 s for it to be pending again
  if [ "$(timeout 5 squeue -h -j "${array}_1" -o %T 2>/dev/null)" = PENDING ]; then
    note "shard 1 pending again: $(timeout 5 squeue -h -j "${array}_1" -o 'reason %r, begins %S')"
    scontrol update JobId="${array}_1" StartTime=now
    break
  fi
  sleep 0.2
done
wait_done 240
[ -f "$run/manifest.json" ] || { show_logs "$run"; fail "no merged manifest after the requeue"; }
restarts=$(grep -c '^nefbm shard 1/3: .* restart [1-9]' "$run/slurm/shard-1.log" || true)
[ "$restarts" -ge 1 ] || { show_logs "$run"; fail "shard 1 did not run again after the requeue"; }
cached=$(tr -d ' \n' <"$run/manifest.shard-1-of-3.json" | { grep -o '"kind":"tile"[^}]*"status":"cached"' || true; } | wc -l)
[ "$cached" -ge 2 ] || fail "the requeued shard 1 rendered its finished tiles again ($cached cached)"
note "requeued shard 1 resumed: $cached tile groups from its checkpoints"
if find "$work/cluster2" -name '*.tmp.*' | grep -q .; then
  fail "temporaries left after the merge: $(find "$work/cluster2" -name '*.tmp.*')"
fi
same_images "$run"
note "requeued run done"
echo "PASS"
