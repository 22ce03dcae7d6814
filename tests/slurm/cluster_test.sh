#!/usr/bin/env bash
# The Slurm side of `hexaglide sweep` end to end, on a one-node Slurm cluster that this test starts
# on localhost under a temporary folder of its own (its slurm.conf, munged with its own key and
# socket, slurmctld and slurmd; nothing of the machine's /etc is used or changed):
#   1. scripts/sweep_slurm.sh submits tests/slurm/sweep_24.json (24 designs) as 4 array tasks and
#      the merge; the merged sweep.csv must be byte for byte that of one unsharded run here, and
#      the 4 shard logs must be there;
#   2. the same with a program that fails for shard 3 only: the merge must fail, logs/shard_3.log
#      must be there and logs/merge.log must name shard 3;
#   3. task 3 resubmitted by hand and merged again (docs/cluster.md): now the single run's bytes;
#   4. hexaglide's options after '--' (--robot, --jobs) on a cluster without OSMesa: the tasks
#      draw nothing and succeed with 2 threads each, the merge's picture fails (exit status 3)
#      and its sweep.csv stays, that of a single run with that robot;
#   5. the same with --no-images after '--': the merge succeeds and draws nothing.
# Then it stops every daemon it started and removes its folder, also when it fails.
#   bash tests/slurm/cluster_test.sh HEXAGLIDE_BINARY   (as root; e.g. build/test/hexaglide)
# Prints SKIPPED and exits 0 only when slurm-wlm and munge are missing and cannot be installed
# (bash scripts/setup.sh cluster installs them).
set -euo pipefail
started=$(date +%s%N)
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
fail() { echo "cluster_test: FAILED: $*" >&2; exit 1; }
elapsed() { awk -v ns=$(( $(date +%s%N) - started )) 'BEGIN { printf "%.1f", ns / 1e9 }'; }

[ $# -eq 1 ] || { echo "usage: bash tests/slurm/cluster_test.sh HEXAGLIDE_BINARY" >&2; exit 2; }
program="$1"
[[ "$program" == */* ]] || program="$(command -v -- "$program" || echo "$program")"
[ -f "$program" ] && [ -x "$program" ] || fail "not an executable file: $1"
program="$(cd "$(dirname "$program")" && pwd)/$(basename "$program")"
spec="$root/tests/slurm/sweep_24.json"

commands=(munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel)
have_all() { for c in "${commands[@]}"; do PATH="$PATH:/usr/sbin:/sbin" command -v "$c" >/dev/null || return 1; done; }
if ! have_all; then
  bash "$root/scripts/setup.sh" cluster >&2 || true
  have_all || { echo "SKIPPED: slurm-wlm and munge are not installed and could not be installed (bash scripts/setup.sh cluster installs them)"; exit 0; }
fi
export PATH="$PATH:/usr/sbin:/sbin"
[ "$(id -u)" -eq 0 ] || fail "run it as root: slurmd must start jobs (CI runs as root)"

tmp="$(mktemp -d /tmp/hexaglide_slurm_XXXXXX)"
conf="$tmp/etc/slurm.conf"
slurm_pids=()  # slurmctld and slurmd, each in the foreground of a background job; and munged's
munged_pid=""

# Every process whose environment has our SLURM_CONF: the daemons, slurmstepd, the jobs.
ours() {
  local dir pid
  for dir in /proc/[0-9]*; do
    pid="${dir#/proc/}"
    [ "$pid" != $$ ] && [ "$pid" != "$BASHPID" ] || continue
    tr '\0' '\n' 2>/dev/null < "$dir/environ" | grep -qxF "SLURM_CONF=$conf" && echo "$pid"
  done
  return 0
}
alive() { local p; for p in "$@"; do kill -0 "$p" 2>/dev/null && return 0; done; return 1; }
wait_gone() {  # wait_gone SECONDS PID...: true when all are gone within SECONDS
  local deadline=$(( $(date +%s) + $1 )); shift
  while alive "$@"; do [ "$(date +%s)" -lt "$deadline" ] || return 1; sleep 0.2; done
}
show_logs() {
  local f
  for f in "$tmp"/log/*; do [ -s "$f" ] && { echo "---- $f (last 40 lines)"; tail -n 40 "$f"; }; done >&2
}
cleanup() {
  local status=$? leftover
  set +e
  trap - EXIT INT TERM
  # A submission still waiting (the test was interrupted): timeout passes the signal on.
  if [ -n "${submit_pid:-}" ] && alive "$submit_pid"; then
    kill -TERM "$submit_pid" 2>/dev/null
    wait_gone 5 "$submit_pid" || kill -KILL "$submit_pid" 2>/dev/null
  fi
  if [ -n "${slurmctld_pid:-}" ] && alive "$slurmctld_pid"; then
    # Jobs first: slurmstepd outlives slurmd by design.
    SLURM_CONF="$conf" scancel --quiet --full --user=root >/dev/null 2>&1
    deadline=$(( $(date +%s) + 15 ))
    while [ -n "$(SLURM_CONF="$conf" squeue -h -o %i 2>/dev/null)" ] && [ "$(date +%s)" -lt "$deadline" ]; do sleep 0.3; done
    SLURM_CONF="$conf" scontrol shutdown >/dev/null 2>&1
  fi
  # The Slurm daemons (after `scontrol shutdown`), then munged, then whatever else still carries
  # our SLURM_CONF (a job, slurmstepd).
  if [ ${#slurm_pids[@]} -gt 0 ]; then
    wait_gone 10 "${slurm_pids[@]}" || { kill -TERM "${slurm_pids[@]}" 2>/dev/null; wait_gone 5 "${slurm_pids[@]}"; } ||
      kill -KILL "${slurm_pids[@]}" 2>/dev/null
  fi
  if [ -n "${munged_pid:-}" ]; then
    kill -TERM "$munged_pid" 2>/dev/null
    wait_gone 5 "$munged_pid" || kill -KILL "$munged_pid" 2>/dev/null
  fi
  mapfile -t leftover < <(ours)
  if [ ${#leftover[@]} -gt 0 ] && ! wait_gone 3 "${leftover[@]}"; then
    echo "cluster_test: killing processes left behind: $(ps -o pid=,args= -p "$(IFS=,; echo "${leftover[*]}")")" >&2
    kill -KILL "${leftover[@]}" 2>/dev/null
  fi
  wait 2>/dev/null
  [ "$status" -eq 0 ] || show_logs
  rm -rf "$tmp"
  echo "cluster_test: cluster stopped and removed; $(elapsed) s in all"
  exit "$status"
}
trap cleanup EXIT
trap 'echo "cluster_test: FAILED: interrupted" >&2; exit 130' INT TERM

# Two free TCP ports side by side, for slurmctld and slurmd (not the usual 6817/6818, so that a
# Slurm of the machine's own does not clash).
listening() {  # the local ports in use, in decimal
  local hex
  for hex in $(awk 'FNR > 1 { sub(/.*:/, "", $2); print $2 }' /proc/net/tcp /proc/net/tcp6 2>/dev/null); do
    echo $(( 16#$hex ))
  done
}
used=" $(listening | tr '\n' ' ') "
port=$(( 20000 + $$ % 20000 ))
while [[ "$used" == *" $port "* || "$used" == *" $((port + 1)) "* ]]; do port=$((port + 2)); done

# munged wants its socket's folder open to all (the clients) and its key's closed to others.
mkdir -p "$tmp"/{etc,log,run,state,spool,munge,munge_key,work}
chmod 755 "$tmp" "$tmp/munge"
chmod 700 "$tmp/munge_key"
node=hexaglide-node
cpus=$(nproc)
memory=$(awk '/^MemTotal:/ { m = int($2 / 1024 / 2); print (m < 1024 ? m : 1024) }' /proc/meminfo)
cat > "$conf" <<EOF
# The test's one-node cluster (tests/slurm/cluster_test.sh).
ClusterName=hexaglide-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MinJobAge=300
KillWait=5
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

# munged with a key, socket, pid, seed and log of its own.
head -c 1024 /dev/urandom > "$tmp/munge_key/munge.key"
chmod 400 "$tmp/munge_key/munge.key"
munged --foreground --key-file="$tmp/munge_key/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge_key/munged.seed" \
  --log-file="$tmp/log/munged.log" >"$tmp/log/munged.out" 2>&1 &
munged_pid=$!
deadline=$(( $(date +%s) + 20 ))
until munge -n -S "$tmp/munge/munge.socket" 2>/dev/null | unmunge -S "$tmp/munge/munge.socket" >/dev/null 2>&1; do
  alive "$munged_pid" || fail "munged did not start"
  [ "$(date +%s)" -lt "$deadline" ] || fail "munged did not answer on $tmp/munge/munge.socket within 20 s"
  sleep 0.2
done

export SLURM_CONF="$conf"
slurmctld -D -i -f "$conf" >"$tmp/log/slurmctld.out" 2>&1 &
slurmctld_pid=$!
slurmd -D -f "$conf" -N "$node" >"$tmp/log/slurmd.out" 2>&1 &
slurmd_pid=$!
slurm_pids=("$slurmctld_pid" "$slurmd_pid")
unset SLURM_CONF  # the shell keeps none, so that `ours` finds only the cluster's processes
slurm() { SLURM_CONF="$conf" "$@"; }
deadline=$(( $(date +%s) + 30 ))
until [ "$(slurm sinfo -h -N -n "$node" -o %T 2>/dev/null)" = idle ]; do
  alive "$slurmctld_pid" || fail "slurmctld exited"
  alive "$slurmd_pid" || fail "slurmd exited"
  [ "$(date +%s)" -lt "$deadline" ] ||
    fail "the node is not idle within 30 s (sinfo: $(slurm sinfo -h -N -o '%N %T %E' 2>&1))"
  sleep 0.2
done
echo "cluster_test: Slurm $(slurm scontrol --version | cut -d' ' -f2) up on localhost:$port ($cpus CPUs) after $(elapsed) s"

cd "$tmp/work"
hexaglide_options=()  # what submit passes to hexaglide after '--'
submit() {  # submit LOG HEXAGLIDE [sweep_slurm.sh args...]: with --wait, at most 90 s
  # In the background, so that a signal to this test ends the wait at once (then the trap).
  HEXAGLIDE="$2" SLURM_CONF="$conf" timeout 90 bash "$root/scripts/sweep_slurm.sh" --wait "${@:3}" \
    --time=00:05:00 --cpus-per-task=1 ${hexaglide_options[@]+-- "${hexaglide_options[@]}"} > "$1" 2>&1 &
  submit_pid=$!
  wait "$submit_pid"
}

# 1. The study in 4 tasks, merged: the same bytes as one run.
study_logs() {  # study_logs DIR: what sweep_slurm.sh printed and the study's logs, on stderr
  local f
  for f in "$1" "$2"/logs/*.log; do [ -f "$f" ] && { echo "---- $f"; tail -n 20 "$f"; }; done >&2
}
out="$tmp/work/hexaglide_output"
submit submit_ok.txt "$program" "$spec" 4 || { study_logs submit_ok.txt "$out"; fail "the sharded study failed"; }
for k in 1 2 3 4; do
  [ -f "$out/logs/shard_$k.log" ] || fail "no log of task $k: $out/logs/shard_$k.log"
  head -n 1 "$out/shards/shard_$k/sweep.csv" | grep -q "^# shard $k/4" ||
    fail "$out/shards/shard_$k/sweep.csv does not start with '# shard $k/4'"
  [ ! -e "$out/shards/shard_$k/sweep.png" ] || fail "task $k drew $out/shards/shard_$k/sweep.png: only the merge draws"
done
[ -f "$out/logs/merge.log" ] || fail "no merge log"
"$program" sweep "$spec" -o singledir > single.txt 2>&1 || { cat single.txt >&2; fail "the single run failed"; }
[ -s "$out/sweep.csv" ] || fail "the merge wrote no sweep.csv"
[ -s "$out/sweep.png" ] || fail "the merge wrote no sweep.png"
cmp "$out/sweep.csv" singledir/sweep.csv ||
  { diff "$out/sweep.csv" singledir/sweep.csv | head -n 20 >&2; fail "the merged sweep.csv differs from the single run's"; }
echo "cluster_test: merged sweep.csv of 4 Slurm tasks = the single run's ($(wc -l < singledir/sweep.csv) lines," \
     "$(wc -c < singledir/sweep.csv) bytes, cmp); shards/shard_{1..4}/sweep.csv start with '# shard K/4'" \
     "and no task drew a picture; logs/shard_{1..4}.log and logs/merge.log there"

# 2. Shard 3 fails: the merge fails and names it.
cat > "$tmp/failing_hexaglide" <<EOF
#!/usr/bin/env bash
if [ -e $(printf %q "$tmp/fail_shard_3") ]; then
  case " \$* " in *" --shard 3/4 "*) echo "failing_hexaglide: failing shard 3/4 on purpose" >&2; exit 1 ;; esac
fi
exec $(printf %q "$program") "\$@"
EOF
chmod +x "$tmp/failing_hexaglide"
touch "$tmp/fail_shard_3"
status=0
submit submit_fail.txt "$tmp/failing_hexaglide" -o failing "$spec" 4 || status=$?
out="$tmp/work/failing"
[ "$status" -ne 0 ] || { cat submit_fail.txt >&2; fail "the merge succeeded although shard 3 failed"; }
[ "$status" -ne 124 ] || { cat submit_fail.txt >&2; fail "the failing study did not end within 90 s"; }
[ -f "$out/logs/shard_3.log" ] || fail "no log of the failed task: $out/logs/shard_3.log"
grep -q "on purpose" "$out/logs/shard_3.log" || fail "logs/shard_3.log does not show the task's error"
grep -q "shard 3" "$out/logs/merge.log" || { cat "$out/logs/merge.log" >&2; fail "logs/merge.log does not name shard 3"; }
[ ! -e "$out/sweep.csv" ] || fail "a failed merge left $out/sweep.csv"
echo "cluster_test: with shard 3 failing the merge failed (--wait exit status $status) and merge.log says:" \
     "$(grep -m1 "shard 3" "$out/logs/merge.log")"

# 3. The way back of docs/cluster.md: task 3 again by hand, then the merge again.
wait_job() {  # wait_job ID: until the job has ended, at most 60 s; prints its state
  local state deadline=$(( $(date +%s) + 60 ))
  while :; do
    state=$(slurm squeue -h -t all -j "$1" -o %T 2>/dev/null | sort -u | tr '\n' ' ')
    case "$state" in *PENDING*|*RUNNING*|*CONFIGURING*|*COMPLETING*|"") ;; *) echo "$state"; return ;; esac
    [ "$(date +%s)" -lt "$deadline" ] || fail "job $1 did not end within 60 s (state: $state)"
    sleep 0.5
  done
}
rm "$tmp/fail_shard_3"
again=$(slurm sbatch --parsable --time=00:05:00 --array=3 --output="$out/logs/shard_%a.log" "$out/jobs/shard.sh")
merge=$(slurm sbatch --parsable --time=00:05:00 --dependency="afterany:$again" --output="$out/logs/merge.log" \
          "$out/jobs/merge.sh")
state=$(wait_job "$merge")
[ "$state" = "COMPLETED " ] || { cat "$out/logs/merge.log" >&2; fail "the merge after task 3 again ended $state"; }
cmp "$out/sweep.csv" singledir/sweep.csv || fail "the merge after task 3 again differs from the single run's"
echo "cluster_test: task 3 resubmitted by hand with jobs/shard.sh and merged again with jobs/merge.sh: sweep.csv" \
     "= the single run's (cmp)"

# 4. hexaglide's options after '--', on nodes without OSMesa (HEXAGLIDE_OSMESA reaches the jobs
# through sbatch's --export=ALL): a robot file given relative to here, and 2 threads per task
# although each has 1 CPU.
echo '{"rail_length": 1400}' > robot.json
"$program" --robot robot.json sweep "$spec" -o singlerobot > single_robot.txt 2>&1 ||
  { cat single_robot.txt >&2; fail "the single run with --robot failed"; }
! cmp -s singlerobot/sweep.csv singledir/sweep.csv || fail "--robot robot.json changes nothing: a useless check"
no_osmesa=/nonexistent/libOSMesa.so.8
hexaglide_options=(--robot robot.json --jobs 2)
status=0
HEXAGLIDE_OSMESA="$no_osmesa" submit submit_flags.txt "$program" -o flags "$spec" 4 || status=$?
out="$tmp/work/flags"
[ "$status" -eq 3 ] || { study_logs submit_flags.txt "$out"; fail "the merge without OSMesa ended with $status, not 3"; }
for k in 1 2 3 4; do
  grep -q "shard $k/4 of 24 designs (.* on 2 threads)" "$out/logs/shard_$k.log" ||
    { study_logs submit_flags.txt "$out"; fail "task $k did not run on 2 threads (--jobs 2 after '--')"; }
  [ ! -e "$out/shards/shard_$k/sweep.png" ] || fail "task $k drew a picture"
done
grep -q -- "--robot $(printf %q "$tmp/work/robot.json")" "$out/jobs/shard.sh" ||
  fail "jobs/shard.sh does not pass the robot file as an absolute path"
grep -q -- "--jobs" "$out/jobs/merge.sh" && fail "jobs/merge.sh passes --jobs to the merge"
grep -q "cannot make the pictures" "$out/logs/merge.log" || { cat "$out/logs/merge.log" >&2; fail "merge.log does not say why there is no picture"; }
grep -q "is written and kept" "$out/logs/merge.log" || { cat "$out/logs/merge.log" >&2; fail "merge.log does not say the CSV is kept"; }
cmp "$out/sweep.csv" singlerobot/sweep.csv || fail "the merge without a picture lost or changed sweep.csv"
[ ! -e "$out/sweep.png" ] || fail "the merge without OSMesa left a sweep.png"
echo "cluster_test: with '-- --robot robot.json --jobs 2' and no OSMesa, the 4 tasks ran on 2 threads each and drew" \
     "nothing; the merge ended with status 3 (no picture) and kept sweep.csv = a single run with that robot (cmp)"

# 5. The same with --no-images after '--': the merge draws nothing and succeeds.
hexaglide_options=(--robot robot.json --no-images)
HEXAGLIDE_OSMESA="$no_osmesa" submit submit_no_images.txt "$program" -o no_images "$spec" 4 ||
  { study_logs submit_no_images.txt "$tmp/work/no_images"; fail "the study with '-- --no-images' failed"; }
hexaglide_options=()
out="$tmp/work/no_images"
grep -q -- "--no-images" "$out/jobs/merge.sh" || fail "jobs/merge.sh does not pass --no-images"
cmp "$out/sweep.csv" singlerobot/sweep.csv || fail "the study with '-- --no-images' differs from the single run's"
[ ! -e "$out/sweep.png" ] || fail "the merge drew sweep.png despite --no-images"
echo "cluster_test: with '-- --robot robot.json --no-images' and no OSMesa the study merged (status 0), no picture"

echo "cluster_test: passed in $(elapsed) s"
