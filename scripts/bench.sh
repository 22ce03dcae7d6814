#!/usr/bin/env bash
# Measures the speed targets: Google Benchmark medians of the hot paths; start-up and the
# batch kinematics as whole processes (scripts/bench_startup.sh, CSV reading and writing
# included); the dynamics, the pictures and frames, the workspace, the ball, the check and the
# design studies (scripts/bench_*.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build/bench" -- hexaglide kinematics_bench workspace_bench calibration_bench \
  identification_bench
bin="$root/build/bench"

echo "== hot paths (medians of 5 repetitions) =="
"$bin/tests/bench/kinematics_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^(Benchmark|BM_.*_median)"
"$bin/tests/bench/workspace_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^BM_.*_median"

echo "== start-up and the batch runs, whole processes beside a C++ hello world (median of 20) =="
bash "$root/scripts/bench_startup.sh" 20 | tail -n +2

echo "== dynamics =="
bash "$root/scripts/bench_dynamics.sh" | grep -E "_median|frames/s"

echo "== pictures =="
bash "$root/scripts/bench_draw.sh" | tail -n 1
bash "$root/scripts/bench_render.sh" | grep -E "frames/s|one draw"
bash "$root/scripts/bench_frames.sh" 5 "$bin/hexaglide"

echo "== workspace and singularities =="
bash "$root/scripts/bench_workspace.sh" "$bin"
echo "== ball =="
bash "$root/scripts/bench_ball.sh" | grep -E "BM_|whole process"
echo "== feasibility check (scripts/bench_check.sh) =="
bash "$root/scripts/bench_check.sh" | grep -E "_median|peak memory"
echo "== design studies (scripts/bench_sweep.sh) =="
bash "$root/scripts/bench_sweep.sh" 5 "$bin/hexaglide"
echo "== calibration and identification =="
for b in calibration_bench identification_bench; do
  "$bin/tests/bench/$b" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^BM_.*_median"
done
