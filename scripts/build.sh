#!/usr/bin/env bash
# Configures and builds one flavour of hexaglide: scripts/build.sh DIR [cmake args...] [-- targets...]
# Quiet on success; shows the log on failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$1"; shift
cmake_args=(); targets=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then shift; targets=("$@"); break; fi
  cmake_args+=("$1"); shift
done
mkdir -p "$dir"
log="$dir/build.log"
if ! { cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}" &&
       cmake --build "$dir" -j"$(nproc)" ${targets:+--target "${targets[@]}"}; } >"$log" 2>&1; then
  tail -n 60 "$log" >&2
  echo "hexaglide: build failed in $dir (full log: $log)" >&2
  exit 1
fi
