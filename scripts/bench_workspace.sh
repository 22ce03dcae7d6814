#!/usr/bin/env bash
# Whole processes of `workspace` and `singularities` as a user waits for them, and the
# program's start-up alone (`hexaglide --version`: loading the executable and its libraries;
# OSMesa only when a picture is drawn), so that the part of each figure that is start-up can be
# told apart.
# Medians of 9 runs (3 for the scan). Targets: workspace at 10 mm without images <= 50 ms,
# at 2 mm <= 0.5 s; the scan at its defaults <= 10 s; accuracy at 10 mm with its picture and
# Monte Carlo check <= 2 s.
# Usage: scripts/bench_workspace.sh [BUILD_DIR]   (default: builds Release in build/bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build/bench}"
if [ $# -eq 0 ]; then
  bash "$here/scripts/setup.sh"
  bash "$here/scripts/build.sh" "$build" -- hexaglide
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

median_ms() {  # median_ms RUNS COMMAND...: the median wall time of RUNS runs, in ms
  local runs=$1; shift
  local times=()
  for _ in $(seq "$runs"); do
    local start end
    start=$(date +%s%N); "$@" > /dev/null; end=$(date +%s%N)
    times+=($(( (end - start) / 1000 )))
  done
  printf '%s\n' "${times[@]}" | sort -n | awk '{ t[NR] = $1 } END { printf "%.1f", t[int((NR + 1) / 2)] / 1000 }'
}

hx="$build/hexaglide"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
startup=$(median_ms 9 "$hx" --version)
echo "start-up (hexaglide --version):              $startup ms"
echo "workspace --no-images, step 10 mm:          $(median_ms 9 "$hx" workspace --no-images -o "$out") ms (target <= 50 ms)"
echo "  the same at (pi/6, pi/6, 0):              $(median_ms 9 "$hx" workspace --no-images --orientation '[pi/6 pi/6 0]' -o "$out") ms"
echo "workspace --no-images, step 2 mm:           $(median_ms 5 "$hx" workspace --no-images --step 2 -o "$out") ms (target <= 500 ms)"
echo "workspace with workspace.png, step 10 mm:   $(median_ms 5 "$hx" workspace -o "$out") ms"
echo "singularities (defaults):                   $(median_ms 3 "$hx" singularities) ms (target <= 10000 ms)"
printf '{"bar_length": 0.05, "rail_point": 0.1, "platform_joint": 0.05, "rail_direction": 0.0005, "encoder_offset": 0.01}' > "$out/tolerances.json"
echo "accuracy --no-images, step 10 mm:           $(median_ms 5 "$hx" accuracy --tolerances "$out/tolerances.json" --no-images -o "$out") ms"
echo "accuracy with accuracy.png, step 10 mm:     $(median_ms 5 "$hx" accuracy --tolerances "$out/tolerances.json" -o "$out") ms (target <= 2000 ms)"
