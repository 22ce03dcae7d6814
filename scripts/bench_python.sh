#!/usr/bin/env bash
# The Python module's speed, whole Python calls (tests/bench/python_bench.py): ik of 1,000,000
# poses, fk of 100,000 heights, one BallSimulation.step; median and best of RUNS (default 5).
#   bash scripts/bench_python.sh [RUNS]
# Wall-clock: on a shared 2-core machine, run it when `uptime` shows it quiet.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build/bench" -- hexaglide_python
PYTHONPATH="$root/build/bench/src/python/module" /usr/bin/python3 "$root/tests/bench/python_bench.py" "${1:-5}"
