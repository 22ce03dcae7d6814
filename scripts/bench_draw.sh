#!/usr/bin/env bash
# The whole `hexaglide draw` process as a user waits for it: start-up, the renderer's
# context, both views at 1024x768 with 4x MSAA, PNG encoding and the two files written.
# Best of 5 runs; target <= 0.5 s.
# Usage: scripts/bench_draw.sh   (builds Release in build/bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build/bench"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh" "$build" -- hexaglide
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
best=""
for run in 1 2 3 4 5; do
  start=$(date +%s%N)
  "$build/hexaglide" draw --pose 200,100,400,pi/6,0,0 -o "$out" >/dev/null
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  echo "draw run $run: $ms ms"
  if [[ -z "$best" || "$ms" -lt "$best" ]]; then best=$ms; fi
done
[[ -s "$out/draw_3d.png" && -s "$out/draw_top.png" ]]
echo "draw, whole process, best of 5: $best ms (target <= 500 ms)"
