#!/usr/bin/env bash
# The grid on a real Slurm: a single-node cluster on localhost (munged, slurmctld and slurmd
# started here, 2 CPUs, no accounting database, all state in a temporary folder, loopback only)
# runs a 4-run manifest as a job array by scripts/grid/slurm/submit.sh, with the figures job
# after it. Mid-run, one task is requeued as a preemption would (`scontrol requeue`) and another
# requeues itself as near its time limit (USR1 to its batch shell). Checks: every CSV complete,
# the two interrupted runs resumed from their checkpoints and wrote exactly the CSV of an
# uninterrupted run, and the figures job ran after every task and drew the figures and tables.
#   tests/slurm/slurm_grid_test.sh SOURCE_DIR BUILD_DIR
# Exits 77 (skip) when Slurm is not installed (tests/slurm/install_slurm.sh installs it as root).
# Bounded: the whole test stops after BUDGET seconds (150); the daemons are stopped on any exit.
set -euo pipefail
src="$(cd "${1:?usage: slurm_grid_test.sh SOURCE_DIR BUILD_DIR}" && pwd)"
build="$(cd "${2:?usage: slurm_grid_test.sh SOURCE_DIR BUILD_DIR}" && pwd)"
budget="${BUDGET:-150}"
for command in munged slurmctld slurmd sbatch scontrol squeue; do
  command -v "$command" > /dev/null ||
    { echo "SKIP: $command not found (tests/slurm/install_slurm.sh installs Slurm as root)"; exit 77; }
done
[[ "$(id -u)" -eq 0 ]] || { echo "SKIP: slurmd runs jobs as root only: run this test as root"; exit 77; }
for program in examples/walker/udil-walker-imitate examples/sweep/udil-sweep-imitate \
               examples/curves/udil-curves; do
  [[ -x "$build/$program" ]] || { echo "FAIL: $build/$program not built" >&2; exit 1; }
done

# munged insists that the folders on its socket's path are searchable by all.
work="$(mktemp -d /tmp/udil-slurm-test.XXXXXX)"
chmod 755 "$work"
mkdir -p "$work"/{munge-key,munge-run,state,spool,run,log,grid,reference}
chmod 700 "$work/munge-key"
export SLURM_CONF="$work/slurm.conf"
started=$SECONDS
log() { echo "[$((SECONDS - started)) s] $*"; }
fail() {
  echo "FAIL: $*" >&2
  for f in "$work"/log/*.log "$work"/grid/slurm/*.out; do
    [[ -f "$f" ]] && { echo "---- $f (last 30 lines)"; tail -n 30 "$f"; } >&2
  done
  exit 1
}
# Waits (polling) until the command succeeds, failing with `what` once the budget is spent.
wait_for() {
  local what="$1"; shift
  until "$@"; do
    (( SECONDS - started < budget )) || fail "timed out after $budget s waiting for $what"
    sleep 0.2
  done
}
pid_of() { cat "$1" 2> /dev/null; }
references=()
stop() {
  set +e
  local group
  for group in "${references[@]}"; do kill -TERM -- "-$group" 2> /dev/null; done
  if [[ -s "$work/run/slurmctld.pid" ]]; then
    # Jobs first: slurmd leaves running jobs behind when it stops.
    scancel --quiet --user="$(id -un)" 2> /dev/null
    for _ in $(seq 1 50); do [[ -z "$(squeue -h 2> /dev/null)" ]] && break; sleep 0.2; done
    scontrol shutdown > /dev/null 2>&1
  fi
  for daemon in slurmd slurmctld munged; do
    local pid
    pid=$(pid_of "$work/run/$daemon.pid")
    [[ -n "$pid" ]] || continue
    for _ in $(seq 1 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2> /dev/null && kill -TERM "$pid"
  done
  [[ -n "${KEEP:-}" ]] && echo "kept $work" || rm -rf "$work"
}
trap stop EXIT

# A free pair of ports on the loopback interface.
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
port=$((20000 + RANDOM % 20000))
until port_free "$port" && port_free $((port + 1)); do port=$((port + 2)); done

log "munged"
dd if=/dev/urandom of="$work/munge-key/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge-key/munge.key"
munged --socket="$work/munge-run/munge.socket" --key-file="$work/munge-key/munge.key" \
  --pid-file="$work/run/munged.pid" --seed-file="$work/munge-run/munged.seed" \
  --log-file="$work/log/munged.log"

cat > "$SLURM_CONF" << EOF
# A one-node cluster on localhost for the udil slurm test (slurm.conf of Slurm 22.05).
ClusterName=udiltest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
AuthType=auth/munge
AuthInfo=socket=$work/munge-run/munge.socket
CredType=cred/munge
SlurmUser=$(id -un)
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
# No cgroups, no accounting database: plain process tracking, job records kept in memory.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdParameters=config_overrides
KillWait=5
MinJobAge=3600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

log "slurmctld and slurmd on 127.0.0.1:$port-$((port + 1))"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
node_idle() {
  local daemon pid
  for daemon in slurmctld slurmd; do
    pid=$(pid_of "$work/run/$daemon.pid") || true
    [[ -z "$pid" ]] || kill -0 "$pid" 2> /dev/null || fail "$daemon stopped"
  done
  [[ "$(sinfo -h -n localhost -o %T 2> /dev/null)" == idle ]]
}
wait_for "the node to be idle" node_idle

# The grid: walker UDIL and GWIL, sweep goal distance and own dense reward (TD3); tiny runs.
manifest="$work/manifest.txt"
FIGURES="pairs sweep sweep-ceiling" SEEDS=0 \
  ONLY='^(hopper_from_cheetah_(udil|gwil)|sweep_longstick_from_gripper_(goal|reward-dense))$' \
  STEPS=4000 HIDDEN=16 EVAL_INTERVAL=1000 EVAL_EPISODES=1 \
  SWEEP_STEPS=30000 SWEEP_HIDDEN=64 SWEEP_EVAL_INTERVAL=5000 SWEEP_EVAL_EPISODES=2 \
  "$src/scripts/grid/manifest.sh" > "$manifest"
mapfile -t runs < <(grep -v '^#' "$manifest" | cut -d' ' -f1)
[[ ${#runs[@]} -eq 4 ]] || fail "expected a manifest of 4 runs, got ${#runs[@]}: ${runs[*]}"
index_of() {
  local i
  for i in "${!runs[@]}"; do [[ "${runs[$i]}" != "$1" ]] || { echo "$i"; return 0; }; done
  fail "no run $1 in the manifest"
}
preempted=$(index_of hopper_from_cheetah_gwil_s0)   # requeued by scontrol, like a preemption
timed_out=$(index_of sweep_longstick_from_gripper_reward-dense_s0)  # requeues itself (USR1)

log "submit ${#runs[@]} runs"
out="$work/grid"
submitted=$(CHECKPOINT_INTERVAL=1000 "$src/scripts/grid/slurm/submit.sh" "$manifest" "$out" "$build") ||
  fail "submit.sh failed"
echo "$submitted"
array=$(sed -n 's/^runs: job array \([0-9]*\),.*/\1/p' <<< "$submitted")
figures=$(sed -n 's/^figures: job \([0-9]*\),.*/\1/p' <<< "$submitted")
[[ -n "$array" && -n "$figures" ]] || fail "submit.sh printed no job ids"

# The uninterrupted runs to compare with, beside the cluster's (each in a process group of its
# own, which stop() ends if the test fails before they do).
for i in "$preempted" "$timed_out"; do
  setsid "$src/scripts/grid/run_task.sh" "$manifest" "$i" "$work/reference" "$build" > /dev/null &
  references+=($!)
done
references_done() { local pid; for pid in "${references[@]}"; do kill -0 "$pid" 2> /dev/null && return 1; done; return 0; }

job_field() {  # JOB FIELD -> the value in scontrol show job
  scontrol show job -o "$1" 2> /dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}
state_is() { [[ "$(job_field "$1" JobState)" == "$2" ]]; }
checkpointed_and_running() {
  [[ -s "$out/checkpoints/${runs[$1]}.ckpt" ]] && state_is "${array}_$1" RUNNING
}
# A requeued task waits (BeginTime) before it may start again; the test does not.
release() {
  wait_for "task $1 to be requeued" state_is "${array}_$1" PENDING
  scontrol update JobId="${array}_$1" StartTime=now
}

# Each of the two is interrupted as soon as it runs and has written its first checkpoint.
interrupt() {  # INDEX: 0 once done
  [[ -z "${interrupted[$1]:-}" ]] || return 0
  if state_is "${array}_$1" COMPLETED; then
    fail "task $1 (${runs[$1]}) ended before it could be interrupted: make its run longer"
  fi
  checkpointed_and_running "$1" || return 1
  if [[ "$1" == "$preempted" ]]; then
    log "requeue task $1 (${runs[$1]}) mid-run"
    scontrol requeue "${array}_$1"
  else
    log "USR1 to task $1's batch shell (${runs[$1]}), as near a time limit"
    scancel --batch --signal=USR1 "${array}_$1"
  fi
  release "$1"
  interrupted[$1]=1
}
declare -A interrupted=()
both_interrupted() {
  local pending=0
  interrupt "$preempted" || pending=1
  interrupt "$timed_out" || pending=1
  return "$pending"
}
wait_for "the first checkpoints of ${runs[$preempted]} and ${runs[$timed_out]}" both_interrupted

finished() {
  local state
  state=$(job_field "$figures" JobState)
  case "$state" in
    COMPLETED) return 0 ;;
    PENDING | RUNNING | CONFIGURING | COMPLETING) return 1 ;;
    *) fail "the figures job $figures ended $state" ;;
  esac
}
wait_for "the figures job" finished
log "figures job done"
wait_for "the uninterrupted runs" references_done
for pid in "${references[@]}"; do wait "$pid" || fail "an uninterrupted reference run failed"; done
references=()  # reaped: their ids are no longer ours to signal

# Every CSV complete: the header and one row per evaluation, the last at --steps.
for i in "${!runs[@]}"; do
  run="${runs[$i]}"
  csv="$out/runs/$run.csv"
  [[ -f "$csv" ]] || fail "$run wrote no CSV"
  line=$(grep -v '^#' "$manifest" | sed -n "$((i + 1))p")
  steps=$(sed -n 's/.*--steps \([0-9]*\).*/\1/p' <<< "$line")
  every=$(sed -n 's/.*--eval-interval \([0-9]*\).*/\1/p' <<< "$line")
  rows=$(($(wc -l < "$csv") - 1))
  [[ "$rows" -eq $((steps / every)) ]] || fail "$run: $rows rows, expected $((steps / every))"
  [[ "$(tail -n 1 "$csv" | cut -d, -f1)" == "$steps" ]] || fail "$run: the last row is not at $steps steps"
  [[ "$(job_field "${array}_$i" JobState)" == COMPLETED ]] || fail "task $i ($run) did not complete"
done
# The interrupted runs: requeued once, resumed from a checkpoint, the uninterrupted run's CSV.
for i in "$preempted" "$timed_out"; do
  run="${runs[$i]}"
  [[ "$(job_field "${array}_$i" Restarts)" == 1 ]] || fail "task $i ($run) was not requeued once"
  grep -q "^resumed from .*$run.ckpt at [1-9][0-9]* env steps" "$out/runs/$run.log" ||
    fail "$run did not resume from its checkpoint"
  cmp "$out/runs/$run.csv" "$work/reference/runs/$run.csv" ||
    fail "$run: the resumed run's CSV differs from the uninterrupted run's"
  log "$run: requeued, resumed ($(grep -o 'at [0-9]* env steps' "$out/runs/$run.log" | head -n 1)), CSV equal"
done
grep -q "time limit near: requeueing" "$out/slurm/run_${array}_$timed_out.out" ||
  fail "task $timed_out did not requeue itself"
# The figures job started only after every task had ended (afterok), and drew every figure.
epoch() { date -d "$1" +%s; }
figures_start=$(epoch "$(job_field "$figures" StartTime)")
for i in "${!runs[@]}"; do
  (( $(epoch "$(job_field "${array}_$i" EndTime)") <= figures_start )) ||
    fail "the figures job started before task $i ended"
done
for figure in hopper_from_cheetah sweep_longstick_from_gripper; do
  [[ "$(head -c 4 "$out/$figure.png" | od -An -c | tr -d ' ')" == "211PNG" ]] ||
    fail "$out/$figure.png is not a PNG"
  grep -q "^|" "$out/$figure.md" || fail "$out/$figure.md has no table"
done
log "passed: 4 tasks, 2 requeued and resumed bit for bit, figures after afterok"
