#!/usr/bin/env bash
# Writes the benchmark trajectory to FILE: a smooth 100 s motion sampled at 1 kHz, 100,000
# poses t,x,y,z,rx,ry,rz, all reachable. Used by scripts/bench.sh and scripts/bench_startup.sh.
set -euo pipefail
awk 'BEGIN {
  print "t,x,y,z,rx,ry,rz"; pi = 3.141592653589793
  for (k = 0; k < 100000; k++) { t = k / 1000.0; w = 2 * pi * t / 20
    printf "%.3f,%.6f,%.6f,%.6f,%.8f,%.8f,%.8f\n", t, 150 * sin(w), 100 * sin(2 * w), 450 + 60 * sin(3 * w),
      0.15 * sin(w), 0.1 * cos(2 * w) - 0.1, 0.2 * sin(w) }
}' > "$1"
