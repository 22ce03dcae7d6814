#!/usr/bin/env bash
# The controller's figures for the record (docs/ball.md "Measured"), from the command
# line as a user would get them: the default steel ball and a ping-pong ball (k = 2/3, 20 mm,
# 2.7 g) on a 100 mm step, the 100 mm circle and figure eight in 4 s, a kick and a 0.5 deg level error; then the
# largest camera latency (in frames at 60 frames/s) the controller stays stable with.
# Usage: scripts/ball_figures.sh   (builds Release in build/bench)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build/bench"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh" "$build" -- hexaglide
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo '{"ball": {"radius": 20, "mass": 0.0027, "inertia_ratio": 0.6666666666666666}}' > "$out/pingpong.json"
ball() { "$build/hexaglide" ball --no-images -o "$out/run" "$@"; }
json() { ball --json "$@"; }
field() { sed -n "s/^  \"$1\": \([^,]*\),\{0,1\}$/\1/p"; }  # a top-level value of the JSON object

for robot in "" "--robot $out/pingpong.json"; do
  if [[ -z "$robot" ]]; then echo "== steel ball, 40 mm, 0.263 kg =="; else echo "== ping-pong ball, 40 mm, 2.7 g, k = 2/3 =="; fi
  for scenario in "--target 100,0" "--path circle" "--path figure8" "--kick 200,100 --kick-time 3" \
                  "--start 40,-30 --target 40,-30 --level-error 0.0052,0.0070 --time 12"; do
    echo "-- ball $scenario"
    ball $robot $scenario | grep -vE "^(Wrote|Ball:|Controller:)"
  done
  # The plate 0.5 deg off level (about a diagonal): the mean error over the last 4 s.
  awk -F, 'NR > 1 && $1 >= 8 { x += $2 - 40; y += $3 + 30; n++ }
           END { printf "level error 0.5 deg: mean error over the last 4 s (%.4f, %.4f) mm\n", x / n, y / n }' \
    "$out/run/ball.csv"
done

# Stable: the 100 mm step settles (2%) within 20 s, the 100 mm circle is tracked within 5 mm
# RMS, and the ball stays on the plate in both.
stable() {
  local step circle
  step=$(json --target 100,0 --time 20 --latency "$1")
  circle=$(json --path circle --time 20 --latency "$1")
  [[ $(field stopped <<<"$step") == null && $(field settling_time <<<"$step") != null &&
     $(field stopped <<<"$circle") == null ]] &&
    awk -v e="$(field path_rms_error <<<"$circle")" 'BEGIN { exit !(e <= 5) }'
}
# A kick of (200, 100) mm/s at 3 s is caught before the ball leaves the plate.
catches_kick() { [[ $(json --kick 200,100 --kick-time 3 --latency "$1" | field stopped) == null ]]; }

largest() {  # largest latency in frames (0..240) for which "$1" holds, by bisection
  local lo=2 hi=240 mid
  while (( hi - lo > 1 )); do
    mid=$(( (lo + hi) / 2 ))
    if "$1" "$mid"; then lo=$mid; else hi=$mid; fi
  done
  echo "$lo"
}
echo "== latency (60 frames/s, 0.5 mm noise) =="
n=$(largest stable)
echo "stable (step settles, circle within 5 mm RMS) up to $n frames ($(awk -v n="$n" 'BEGIN { printf "%.3f", n / 60 }') s); not at $((n + 1))"
n=$(largest catches_kick)
echo "a (200, 100) mm/s kick caught on the plate up to $n frames ($(awk -v n="$n" 'BEGIN { printf "%.3f", n / 60 }') s)"
