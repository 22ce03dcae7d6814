#!/usr/bin/env bash
# Runs a design study (`hexaglide sweep SPEC`) on a Slurm cluster: submits a job array of N tasks,
# task K running `hexaglide sweep SPEC --shard K/N`, and one merge job that waits for all of them
# (afterany: it runs even when a task failed, and then names the missing shard) and joins their
# CSVs with `hexaglide sweep --merge` into OUT/sweep.csv and OUT/sweep.png. Then it exits; it
# waits only with --wait, and resubmits nothing by itself. See docs/cluster.md.
#   bash scripts/sweep_slurm.sh [-o DIR] [--wait] SPEC N [sbatch options...] [-- hexaglide options...]
# e.g.  bash scripts/sweep_slurm.sh study.json 20 --partition=short --time=02:00:00 --cpus-per-task=4
#       bash scripts/sweep_slurm.sh study.json 20 --partition=short -- --robot lab.json --no-images
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: sweep_slurm.sh [-o DIR] [--wait] SPEC N [sbatch options...] [-- hexaglide options...]

Submits `hexaglide sweep SPEC` to Slurm as a job array of N tasks (task K runs shard K/N) and a
merge job that runs after all of them, even when some failed, and joins their CSVs.

  SPEC                  the study's JSON file (paths in it are relative to it)
  N                     the number of array tasks (shards), a positive integer
  sbatch options        passed to both sbatch calls, e.g. --partition=short --time=02:00:00
                        --cpus-per-task=4 (each task runs hexaglide with --jobs = its CPUs)
  -- hexaglide options  after a '--': passed to hexaglide in every task and in the merge, e.g.
                        -- --robot base.json --jobs 8 --no-images --width 1600 --height 1200
                        (--jobs to the tasks only, instead of their CPUs; --robot FILE made an
                        absolute path; -o, --shard and --merge are the script's own)
  -o, --output-dir DIR  the output folder, default hexaglide_output in the current folder; it
                        must be on a file system that the compute nodes share
  --wait                wait for the merge job and exit with its status (0: the study is merged)
  -h, --help            this help

Environment: HEXAGLIDE  the program to run (default: hexaglide on PATH); it must be at the same
                        path on the compute nodes.

Writes, under DIR:   sweep.csv, sweep.png     the merged study (by the merge job)
                     shards/shard_K/          task K's sweep.csv (the tasks draw no picture)
                     logs/shard_K.log         task K's output;  logs/merge.log  the merge's
                     jobs/shard.sh, merge.sh  the two batch scripts, to resubmit one task by hand
Exit status: 0 submitted (with --wait: merged); 1 Slurm refused; 2 bad input; 3 DIR not writable;
with --wait, the merge job's status when it failed (2: a shard is missing).
EOF
}

die() { echo "sweep_slurm.sh: $1" >&2; exit "${2:-2}"; }

out=hexaglide_output
wait=0
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    -o|--output-dir) [ $# -ge 2 ] || die "$1 needs a folder"; out="$2"; shift 2 ;;
    --output-dir=*) out="${1#*=}"; shift ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    -*) die "unknown option $1 (options of sbatch go after SPEC and N; --help shows the usage)" ;;
    *) break ;;
  esac
done
[ $# -ge 2 ] || { usage >&2; exit 2; }
spec="$1"; n="$2"; shift 2
# sbatch's options up to a '--', hexaglide's after it.
sbatch_options=()
program_options=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then shift; program_options=("$@"); break; fi
  sbatch_options+=("$1"); shift
done

[ -f "$spec" ] || die "no such SPEC file: $spec"
[ -r "$spec" ] || die "SPEC file is not readable: $spec"
[[ "$n" =~ ^[1-9][0-9]*$ ]] || die "N must be a positive integer (the number of tasks), not '$n'"
[ -n "$out" ] || die "the output folder is empty"

program="${HEXAGLIDE:-hexaglide}"
if [[ "$program" != */* ]]; then
  found="$(command -v -- "$program" 2>/dev/null)" ||
    die "cannot find '$program' on PATH; put it there or set HEXAGLIDE=/path/to/hexaglide"
  program="$found"
fi
[ -f "$program" ] && [ -x "$program" ] ||
  die "the program '$program' is not an executable file${HEXAGLIDE:+ (from HEXAGLIDE)}"
program="$(cd "$(dirname "$program")" && pwd)/$(basename "$program")"
spec="$(cd "$(dirname "$spec")" && pwd)/$(basename "$spec")"

# hexaglide's options: the tasks' and the merge's (no --jobs: it computes nothing). A robot file
# is made absolute, as SPEC is, for the nodes and for a resubmission from another folder.
absolute_file() {  # absolute_file FLAG FILE: FILE as an absolute path, or die naming FLAG
  [ -f "$2" ] && [ -r "$2" ] || die "$1: no such readable file: $2"
  printf '%s/%s' "$(cd "$(dirname "$2")" && pwd)" "$(basename "$2")"
}
task_options=()
merge_options=()
user_jobs=0
set -- "${program_options[@]}"
while [ $# -gt 0 ]; do
  case "$1" in
    -o|--output-dir|--output-dir=*|--shard|--shard=*|--merge|--merge=*)
      die "$1 after '--' is the script's own: choose the folder with -o DIR before SPEC" ;;
    --robot)
      [ $# -ge 2 ] || die "--robot needs a file"
      file="$(absolute_file --robot "$2")" || exit 2
      task_options+=(--robot "$file"); merge_options+=(--robot "$file"); shift 2 ;;
    --robot=*)
      file="$(absolute_file --robot "${1#*=}")" || exit 2
      task_options+=(--robot "$file"); merge_options+=(--robot "$file"); shift ;;
    --jobs)
      [ $# -ge 2 ] || die "--jobs needs a number"
      task_options+=(--jobs "$2"); user_jobs=1; shift 2 ;;
    --jobs=*) task_options+=("$1"); user_jobs=1; shift ;;
    *) task_options+=("$1"); merge_options+=("$1"); shift ;;
  esac
done
# Without --jobs, each task takes the CPUs Slurm gave it.
jobs_option=' --jobs "${SLURM_CPUS_PER_TASK:-1}"'
[ "$user_jobs" = 0 ] || jobs_option=""
quoted() { [ $# -eq 0 ] || printf ' %q' "$@"; }
command -v sbatch >/dev/null || die "sbatch is not on PATH: run this on a Slurm login node"

mkdir -p "$out" || die "cannot create the output folder $out" 3
out="$(cd "$out" && pwd)"
if [ -e "$out/shards" ]; then
  die "$out/shards exists: a study was submitted to this folder before (it may still be running:
  squeue --me). Remove $out/shards and $out/logs, or choose another folder with -o DIR"
fi
mkdir -p "$out/shards" "$out/logs" "$out/jobs" || die "cannot write to $out" 3

q() { printf '%q' "$1"; }
# Task K: its shard into shards/shard_K (emptied first, so that no older CSV can pass for this
# run's). hexaglide writes its files whole or not at all, so a CSV there is this run's complete
# result: a task that fails after writing it keeps it; one that fails before leaves none, and the
# merge names its shard as missing.
cat > "$out/jobs/shard.sh" <<EOF
#!/usr/bin/env bash
# Written by scripts/sweep_slurm.sh: task K of the study's job array, shard K/$n of $(q "$spec").
# Resubmit one task by hand with:  sbatch [your options] --array=K --output=$(q "$out/logs/shard_%a.log") $(q "$out/jobs/shard.sh")
#SBATCH --job-name=hexaglide-sweep
set -uo pipefail
k="\${SLURM_ARRAY_TASK_ID:?not an array task: submit with --array=K}"
dir=$(q "$out/shards")/shard_\$k
echo "sweep_slurm: shard \$k/$n on \$(hostname) with \${SLURM_CPUS_PER_TASK:-1} CPU(s), job \${SLURM_JOB_ID:-?}, \$(date '+%F %T')"
rm -rf "\$dir"
status=0
$(q "$program") sweep $(q "$spec") --shard "\$k/$n"$jobs_option$(quoted "${task_options[@]}") -o "\$dir" || status=\$?
if [ "\$status" -ne 0 ]; then
  if [ -f "\$dir/sweep.csv" ]; then
    echo "sweep_slurm: task \$k failed with exit status \$status after writing its CSV, which is complete and kept" >&2
  else
    echo "sweep_slurm: task \$k failed with exit status \$status; it leaves no CSV" >&2
  fi
fi
exit "\$status"
EOF
# The merge: the CSVs of the tasks that succeeded; hexaglide names the shards that are missing.
cat > "$out/jobs/merge.sh" <<EOF
#!/usr/bin/env bash
# Written by scripts/sweep_slurm.sh: joins the $n shards' CSVs of $(q "$spec").
# Resubmit by hand with:  sbatch [your options] --output=$(q "$out/logs/merge.log") $(q "$out/jobs/merge.sh")
#SBATCH --job-name=hexaglide-sweep-merge
set -uo pipefail
out=$(q "$out")
echo "sweep_slurm: merging $n shards on \$(hostname), job \${SLURM_JOB_ID:-?}, \$(date '+%F %T')"
csvs=()
for ((k = 1; k <= $n; k++)); do
  if [ -f "\$out/shards/shard_\$k/sweep.csv" ]; then
    csvs+=("\$out/shards/shard_\$k/sweep.csv")
  else
    echo "sweep_slurm: array task \$k left no CSV; its log: \$out/logs/shard_\$k.log" >&2
  fi
done
# No older result may pass for this study's when the merge fails.
rm -f "\$out/sweep.csv" "\$out/sweep.png"
if [ \${#csvs[@]} -eq 0 ]; then
  echo "sweep_slurm: no task of the array left a CSV; nothing to merge" >&2
  exit 2
fi
exec $(q "$program") sweep --merge "\${csvs[@]}"$(quoted "${merge_options[@]}") -o "\$out"
EOF
chmod +x "$out/jobs/shard.sh" "$out/jobs/merge.sh"

# The user's options first, so that the array, the logs and the dependency stay as set here.
if ! array_id="$(sbatch --parsable "${sbatch_options[@]}" --array="1-$n" --output="$out/logs/shard_%a.log" \
                  "$out/jobs/shard.sh")"; then
  rm -rf "$out/shards" "$out/jobs"; rmdir "$out/logs" 2>/dev/null || true  # so that it can be retried
  die "sbatch refused the job array (its message is above); nothing was submitted" 1
fi
array_id="${array_id%%;*}"
if ! merge_id="$(sbatch --parsable "${sbatch_options[@]}" --dependency="afterany:$array_id" \
                  --output="$out/logs/merge.log" "$out/jobs/merge.sh")"; then
  scancel "$array_id" 2>/dev/null || true
  die "sbatch refused the merge job (its message is above); cancelled the array job $array_id" 1
fi
merge_id="${merge_id%%;*}"

echo "Submitted the array job $array_id ($n tasks, shard K/$n each) and the merge job $merge_id (after it)"
echo "Results: $out/sweep.csv and $out/sweep.png (shards in $out/shards)"
echo "Logs:    $out/logs/shard_K.log (K = 1..$n) and $out/logs/merge.log"
echo "Follow:  squeue -j $array_id,$merge_id"
[ "$wait" = 1 ] || exit 0

# --wait: poll the merge job until it ends (no accounting needed: slurmctld keeps an ended job
# for MinJobAge, 300 s by default, and we look every 2 s).
while :; do
  if ! info="$(scontrol show job -o "$merge_id" 2>&1)"; then
    die "the merge job $merge_id is no longer known to Slurm ($info); see $out/logs/merge.log" 1
  fi
  state="$(sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' <<<"$info")"
  case "$state" in
    PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|RESIZING|"") sleep 1 ;;
    *) break ;;
  esac
done
code="$(sed -n 's/.* ExitCode=\([0-9]*\):\([0-9]*\).*/\1 \2/p' <<<"$info")"
read -r status signal <<<"${code:-1 0}"
[ "$signal" = 0 ] && signal="" || signal=", signal $signal"
echo "The merge job $merge_id ended: $state, exit status $status$signal"
if [ "$state" = COMPLETED ] && [ "$status" = 0 ]; then exit 0; fi
echo "sweep_slurm.sh: the merge failed; its log ($out/logs/merge.log):" >&2
tail -n 20 "$out/logs/merge.log" >&2 2>/dev/null || true
[ "$status" != 0 ] && exit "$status"
exit 1
