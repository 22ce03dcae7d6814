#!/usr/bin/env bash
# The renderer's speed end to end (issue 3): 120 video frames at 1024x768 with 4x MSAA, each
# rendered, encoded to PNG on the second thread and written to a file in a temporary folder;
# then the time of one `draw` picture pair. Target: >= 20 frames/s; one draw <= 0.5 s.
# Usage: scripts/bench_render.sh [BUILD_DIR [FRAMES]]   (default build-render, 120)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build-render}"
frames="${2:-120}"
if [[ ! -x "$build/tests/render/render_bench" ]]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target render_bench -j"$(nproc)" >/dev/null
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$build/tests/render/render_bench" "$out" "$frames"
written=$(find "$out" -name 'frame_*.png' | wc -l)
echo "frames written: $written"
[[ "$written" -eq "$frames" ]]
