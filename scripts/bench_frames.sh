#!/usr/bin/env bash
# Frames per second end to end, whole processes (docs/benchmarks.md): `video --frames 120`,
# `fd --time 4 --fps 30` (121 frames) and `ball --time 4 --fps 30` (121 frames) at 1024 x 768
# with 4x anti-aliasing, each the median of RUNS runs (default 5), taking turns. Each run starts
# the program, computes, renders, encodes and writes every PNG (and, for ball, ball.csv and
# ball.png) and exits. Target: >= 50 frames/s for each. Also the same runs without pictures,
# to tell the frames' share.
# Usage: scripts/bench_frames.sh [RUNS] [PROGRAM]   (default: builds Release in build/bench)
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
forces="[-4.905+0.3*sin(5*t) -4.905 -4.905 -4.905 -4.905 -4.905-0.3*sin(5*t)]"
declare -A command=(
  [video]="video --frames 120 --to 200,100,400,pi/6,0,0"
  [fd]="fd --forces '$forces' --time 4 --fps 30"
  [ball]="ball --time 4 --fps 30"
)
declare -A folder=([video]=video [fd]=fd_frames [ball]=ball_frames)
declare -A times
for ((r = 0; r < runs; ++r)); do
  for name in video fd ball; do
    start=$(date +%s%N)
    eval "\"$program\" ${command[$name]} -o \"$out/$name\"" >/dev/null 2>&1
    times[$name]+="$(( ($(date +%s%N) - start) / 1000000 )) "
  done
done
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
for name in video fd ball; do
  frames=$(find "$out/$name/${folder[$name]}" -name 'frame_*.png' | wc -l)
  ms=$(echo "${times[$name]}" | median)
  start=$(date +%s%N)
  if [[ "$name" != video ]]; then
    eval "\"$program\" ${command[$name]} --no-images -o \"$out/plain\"" >/dev/null 2>&1
  fi
  plain=$(( ($(date +%s%N) - start) / 1000000 ))
  echo "$name: $frames frames, median ${ms} ms of ${runs} (${times[$name]% }): $(( frames * 1000 / (ms > 0 ? ms : 1) )) frames/s whole process (target >= 50); without pictures ${plain} ms"
done
