#!/usr/bin/env bash
# The ball's speed targets (docs/benchmarks.md): Google Benchmark medians of one ball step (<= 0.5 us),
# one controller step (<= 5 us) and a 10 s scenario in the core; then the whole
# `hexaglide ball --no-images` process for a 10 s controlled run, best of 5 (<= 0.1 s).
# Usage: scripts/bench_ball.sh   (builds Release in build/bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build/bench"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh" "$build" -- hexaglide ball_bench
echo "== ball hot paths (medians of 5 repetitions; load: $(cut -d' ' -f1-3 /proc/loadavg)) =="
"$build/tests/bench/ball_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^(Benchmark|BM_.*_median)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for scenario in "--target 100,0" "--path circle"; do
  best=""
  for run in 1 2 3 4 5; do
    start=$(date +%s%N)
    "$build/hexaglide" ball --no-images --time 10 $scenario -o "$out" >/dev/null
    ms=$(( ($(date +%s%N) - start) / 1000000 ))
    if [[ -z "$best" || "$ms" -lt "$best" ]]; then best=$ms; fi
  done
  [[ -s "$out/ball.csv" ]]
  echo "ball --no-images --time 10 $scenario, whole process (ball.csv written), best of 5: $best ms (target <= 100 ms)"
done
