#!/usr/bin/env bash
# Start-up and batch runs, whole processes, beside a C++ hello world built and run the same way:
# median (and best) wall-clock time and median peak RSS of RUNS runs each (default 20).
#   bash scripts/bench_startup.sh [RUNS]
# Targets: --version and jacobian --json within 3 ms of the hello world and under 10 MB;
# ik --trajectory of 100,000 poses within 0.1 s; fk --actuators-file of 100,000 samples within
# 0.17 s. Wall-clock: on a shared 2-core machine, run it when `uptime` shows it quiet.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-20}"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build/bench" -- hexaglide hello_world process_timer
bin="$root/build/bench"
timer="$bin/tests/bench/process_timer"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
bash "$root/scripts/bench_poses.sh" "$tmp/poses.csv"
"$bin/hexaglide" ik --trajectory "$tmp/poses.csv" -o "$tmp/ik" >/dev/null  # the slider log for fk

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg); $runs runs of each, taking turns"
labels=("C++ hello world" "hexaglide --version" "hexaglide jacobian --pose 200,100,400,pi/6,0,0 --json"
        "hexaglide ik --trajectory (100,000 poses)" "hexaglide fk --actuators-file (100,000 samples)")
targets=("(the baseline)" "(target: hello + 3 ms, < 10 MB)" "(target: hello + 3 ms, < 10 MB)"
         "(target: <= 100 ms)" "(target: <= 170 ms)")
mapfile -t results < <("$timer" "$runs" "$bin/tests/bench/hello_world" \
  -- "$bin/hexaglide" --version \
  -- "$bin/hexaglide" jacobian --pose 200,100,400,pi/6,0,0 --json \
  -- "$bin/hexaglide" ik --trajectory "$tmp/poses.csv" -o "$tmp/ik2" \
  -- "$bin/hexaglide" fk --actuators-file "$tmp/ik/ik_actuators.csv" -o "$tmp/fk")
read -r hello_ms _ _ <<<"${results[0]}"
printf '%-54s %9s %9s %10s %8s\n' "run" "median" "best" "- hello" "RSS"
for i in "${!labels[@]}"; do
  read -r ms best kb <<<"${results[$i]}"
  printf '%-54s %6.2f ms %6.2f ms %+7.2f ms %5.1f MB  %s\n' "${labels[$i]}" "$ms" "$best" \
    "$(awk -v a="$ms" -v b="$hello_ms" 'BEGIN { print a - b }')" "$(awk -v k="$kb" 'BEGIN { print k / 1024 }')" \
    "${targets[$i]}"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
