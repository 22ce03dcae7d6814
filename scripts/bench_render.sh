#!/usr/bin/env bash
# The renderer's speed end to end: 120 video frames at 1024x768 with 4x MSAA, each
# rendered, encoded to PNG on the second thread and written to a file in a temporary folder;
# then the time of one `draw` picture pair; then the real `hexaglide video` command, timed as a
# whole process. Target: >= 20 frames/s; one draw <= 0.5 s (scripts/bench_draw.sh: the process).
# Usage: scripts/bench_render.sh [FRAMES]   (default 120; builds Release in build/bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build/bench"
frames="${1:-120}"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh" "$build" -- hexaglide render_bench
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$build/tests/render/render_bench" "$out" "$frames"
written=$(find "$out" -name 'frame_*.png' | wc -l)
echo "frames written: $written"
[[ "$written" -eq "$frames" ]]

# The real command: `hexaglide video --frames FRAMES` at 1024x768, the whole process
# (start-up, IK check of every pose, render, encode, write, one `Wrote` line a frame).
start=$(date +%s%N)
"$build/hexaglide" video --frames "$frames" --to 200,100,400,pi/6,0,0 -o "$out/app" >/dev/null
ms=$(( ($(date +%s%N) - start) / 1000000 ))
written=$(find "$out/app/video" -name 'frame_*.png' | wc -l)
[[ "$written" -eq "$frames" ]]
echo "hexaglide video --frames $frames: $ms ms, $(( frames * 1000 / (ms > 0 ? ms : 1) )) frames/s end to end (target >= 20)"
