#!/usr/bin/env bash
# The dynamics' speed targets: the Google Benchmark medians of tests/bench/dynamics_bench
# (one RK4 step <= 2 us; 10 s at dt = 1 ms <= 20 ms; inverse dynamics of 10,000 samples
# <= 10 ms; the fd and id commands in-process without images), then `fd` rendering its frames
# at 1024 x 768, timed as a whole process (target >= 20 frames/s, the video's rate).
# Usage: scripts/bench_dynamics.sh [SECONDS]   (simulated time, default 4: 121 frames at 30/s)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/bench"
seconds="${1:-4}"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$build" -- hexaglide dynamics_bench

echo "== dynamics (medians of 5 repetitions) =="
"$build/tests/bench/dynamics_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_display_aggregates_only=true 2>/dev/null | grep -E "^(Benchmark|BM_.*_median)"

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
forces="[-4.905+0.3*sin(5*t) -4.905 -4.905 -4.905 -4.905 -4.905-0.3*sin(5*t)]"
# The same run without images, to tell the frames' time from the simulation's.
start=$(date +%s%N)
"$build/hexaglide" fd --forces "$forces" --time "$seconds" --no-images -o "$out/plain" >/dev/null
plain_ms=$(( ($(date +%s%N) - start) / 1000000 ))
start=$(date +%s%N)
"$build/hexaglide" fd --forces "$forces" --time "$seconds" --fps 30 -o "$out/frames" >/dev/null
ms=$(( ($(date +%s%N) - start) / 1000000 ))
frames=$(find "$out/frames/fd_frames" -name 'frame_*.png' | wc -l)
echo "hexaglide fd --time $seconds --fps 30 (1024 x 768): $frames frames in $ms ms, whole process" \
     "($plain_ms ms of it without images): $(( frames * 1000 / (ms > 0 ? ms : 1) )) frames/s end to end (target >= 20)"
