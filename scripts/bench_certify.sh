#!/usr/bin/env bash
# The whole `hexaglide certify --find-limit` on the thesis' robot: the interval
# [certified angle, singular angle] to 0.01 rad over the whole base, both cores. Target: at most
# 10 minutes. Prints the machine's load before each run (the figure means little on a busy
# machine), each run's boxes, wall and CPU time and both angles, and the median wall time.
# Usage: scripts/bench_certify.sh [RUNS] [extra certify flags, e.g. --min-bar-angle 0.2]
#        (builds Release in build/bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build/bench"
runs="${1:-3}"
shift || true
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh" "$build" -- hexaglide
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
walls=()
for run in $(seq 1 "$runs"); do
  echo "run $run: load average $(cut -d' ' -f1-3 /proc/loadavg)"
  start=$(date +%s%N)
  /usr/bin/time -f "%U %S" -o "$out/cpu" "$build/hexaglide" certify --find-limit --no-images "$@" -o "$out" > "$out/report"
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  read -r user sys < "$out/cpu"
  echo "  wall $((ms / 1000)).$(( (ms % 1000) / 100 )) s, CPU $user s user + $sys s system"
  grep -E "^(  step|Boxes:|Certified angle|Singular angle|Interval)" "$out/report" | sed 's/^/  /'
  walls+=("$ms")
done
median=$(printf '%s\n' "${walls[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR + 1) / 2)]}')
echo "certify --find-limit, whole process, median of $runs: $((median / 1000)).$(( (median % 1000) / 100 )) s (target <= 600 s)"
