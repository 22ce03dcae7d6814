#!/usr/bin/env bash
# Measures the speed targets: Google Benchmark medians of the hot paths, whole runs of the
# batch kinematics (CSV reading and writing included), best of 5; then the pictures
# (scripts/bench_draw.sh, scripts/bench_render.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build/bench" -- hexaglide kinematics_bench workspace_bench
bin="$root/build/bench"

echo "== hot paths (medians of 5 repetitions) =="
"$bin/tests/bench/kinematics_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^(Benchmark|BM_.*_median)"
"$bin/tests/bench/workspace_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^BM_.*_median"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
bash "$root/scripts/bench_poses.sh" "$tmp/poses.csv"

best_of_5() {  # prints the best wall time in seconds of 5 runs of "$@"
  local best="" start end s
  for _ in 1 2 3 4 5; do
    start=$(date +%s%N); "$@" > /dev/null; end=$(date +%s%N)
    s=$(awk -v ns=$((end - start)) 'BEGIN { printf "%.3f", ns / 1e9 }')
    if [ -z "$best" ] || awk -v a="$s" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$s; fi
  done
  echo "$best"
}

echo "== whole runs (best of 5) =="
echo "ik --trajectory, 100,000 poses:        $(best_of_5 "$bin/hexaglide" ik --trajectory "$tmp/poses.csv" -o "$tmp/ik") s (target <= 0.3 s)"
echo "fk --actuators-file, 100,000 samples:  $(best_of_5 "$bin/hexaglide" fk --actuators-file "$tmp/ik/ik_actuators.csv" -o "$tmp/fk") s (target <= 0.5 s)"

echo "== dynamics =="
bash "$root/scripts/bench_dynamics.sh" | grep -E "_median|frames/s"

echo "== pictures =="
bash "$root/scripts/bench_draw.sh" | tail -n 1
bash "$root/scripts/bench_render.sh" | grep -E "frames/s|one draw"

echo "== workspace and singularities (issue 6) =="
bash "$root/scripts/bench_workspace.sh" "$bin"
echo "== ball =="
bash "$root/scripts/bench_ball.sh" | grep -E "BM_|whole process"
