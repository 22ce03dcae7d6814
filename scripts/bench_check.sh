#!/usr/bin/env bash
# The feasibility check's speed targets: the Google Benchmark medians of
# tests/bench/feasibility_bench (check of 10,000 samples with lab.json's dynamics and
# collisions <= 20 ms; the retiming of a 1,000-point path <= 20 ms before its re-check), then
# `check` over a 1 kHz log of an hour (3.6 million rows, about 250 MB of CSV) as a whole
# process: its time and its peak memory, against a log of 36 s (36,000 rows), to show that it
# streams in constant memory.
# Usage: scripts/bench_check.sh [ROWS]   (default 3600000)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/bench"
rows="${1:-3600000}"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$build" -- hexaglide feasibility_bench

echo "== feasibility (medians of 5 repetitions) =="
"$build/tests/bench/feasibility_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^(Benchmark|BM_.*_median)"

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# A slow circle with a tilt, one row per ms.
log() {
  awk -v n="$1" 'BEGIN { print "t,x,y,z,rx,ry,rz";
    for (k = 0; k < n; ++k) { t = k / 1000; w = t / 10;
      printf "%.3f,%.6f,%.6f,420,%.6f,%.6f,0\n", t, 80 * sin(w), 80 * cos(w) - 80, 0.05 * sin(w), 0.05 * cos(w) } }'
}
for n in 36000 "$rows"; do
  log "$n" > "$out/log.csv"
  /usr/bin/time -f "%e %M" -o "$out/time" "$build/hexaglide" --robot "$root/assets/robots/lab.json" check \
    --no-images --trajectory "$out/log.csv" -o "$out/result" > /dev/null
  read -r seconds kb < "$out/time"
  echo "hexaglide check --no-images, lab.json, $n rows at 1 ms: $seconds s, peak memory $(( kb / 1024 )) MB" \
       "($(awk -v n="$n" -v s="$seconds" 'BEGIN { printf "%.2f", (s > 0 ? n / s / 1e6 : 0) }') million rows/s)"
done
