#!/usr/bin/env bash
# A design study's speed (docs/benchmarks.md): `hexaglide sweep` of 40 designs (bar_length over 40
# values; the workspace at two orientations, 10 mm step, per design), without pictures, as whole
# processes, the median of RUNS runs (default 5) with --jobs 1 and with --jobs 2, taking turns.
# Targets: --jobs 2 at least 1.8 times as fast as --jobs 1; per design, at most 5 ms beyond the
# time its figures take (the run's JSON gives that time, summed over the designs).
# Usage: scripts/bench_sweep.sh [RUNS] [PROGRAM]   (default: builds Release in build/bench)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-5}"
program="${2:-}"
if [[ -z "$program" ]]; then
  bash "$root/scripts/setup.sh"
  bash "$root/scripts/build.sh" "$root/build/bench" -- hexaglide
  program="$root/build/bench/hexaglide"
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cat >"$out/study.json" <<'SPEC'
{ "vary": { "bar_length": { "from": 950, "to": 1145, "step": 5 } },
  "figures": { "workspace": { "orientations": [[0, 0, 0], [0.3, 0.2, 0]], "step": 10 } } }
SPEC
declare -A times figure
for ((r = 0; r < runs; ++r)); do
  for jobs in 1 2; do
    start=$(date +%s%N)
    json="$("$program" --json --no-images sweep "$out/study.json" --jobs "$jobs" -o "$out/j$jobs")"
    times[$jobs]+="$(( ($(date +%s%N) - start) / 1000 )) "
    figure[$jobs]+="$(echo "$json" | sed -n 's/.*"figure_seconds": \([0-9.e+-]*\).*/\1/p') "
  done
done
cmp "$out/j1/sweep.csv" "$out/j2/sweep.csv"
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
one=$(echo "${times[1]}" | median)
two=$(echo "${times[2]}" | median)
figures=$(echo "${figure[1]}" | median)
designs=$(( $(wc -l <"$out/j1/sweep.csv") - 1 ))
awk -v one="$one" -v two="$two" -v f="$figures" -v n="$designs" 'BEGIN {
  printf "sweep of %d designs, whole process: --jobs 1 %.3f s, --jobs 2 %.3f s: %.2f times as fast (target >= 1.8)\n",
         n, one / 1e6, two / 1e6, one / two
  printf "  the figures themselves: %.3f s (median over runs); overhead per design with --jobs 1: %.2f ms (target <= 5 ms)\n",
         f, (one / 1e6 - f) / n * 1e3
}'
