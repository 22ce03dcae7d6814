#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang (-fsanitize=fuzzer,address,undefined)
# and runs each for SECONDS (default 600), one after the other:
#   bash scripts/fuzz.sh [SECONDS] [HARNESS...]
# Each harness grows its working corpus in build/fuzz/corpus/<harness>/ from the seeds in
# tests/fuzz/<harness>/ (which it only reads); an input that breaks it is written to
# build/fuzz/findings/<harness>/ and the script goes on with the next harness. At the end it
# prints, per harness, the executions run, the corpus size and the findings. Keep a finding as
# a regression case: fix the bug, then copy the file into tests/fuzz/<harness>/ (the test
# suite replays those folders). Env: FUZZ_JOBS=2 runs two harnesses at once.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-600}"
shift || true
bash "$root/scripts/setup.sh" fuzz
build="$root/build/fuzz"
CC=clang CXX=clang++ bash "$root/scripts/build.sh" "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXAGLIDE_FUZZ=ON

harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for exe in "$build"/tests/fuzz/fuzz_*; do harnesses+=("$(basename "$exe" | sed 's/^fuzz_//')"); done
fi

run_one() {
  local h="$1" exe="$build/tests/fuzz/fuzz_$1"
  [ -x "$exe" ] || { echo "fuzz.sh: no harness '$h' (built: $(ls "$build/tests/fuzz" | grep '^fuzz_' | tr '\n' ' '))" >&2; return 1; }
  mkdir -p "$build/corpus/$h" "$build/findings/$h"
  echo "== $h: ${seconds} s ==" >&2
  # -rss_limit_mb: ASan's shadow memory counts; -timeout: a hang is a finding too.
  local mode=()
  # The menu runs whole commands, and some answers ask for long but bounded work (101 s of
  # forward dynamics at 1 ms: 0.15 s in Release, over 10 s under the fuzzer's instrumentation).
  # Its harness runs in fork mode, which keeps an input that times out as a finding and goes on.
  [ "$h" = menu_lines ] && mode=(-fork=1 -ignore_timeouts=1)
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "$exe" "${mode[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$build/findings/$h/" "$build/corpus/$h" "$root/tests/fuzz/$h" \
      >"$build/$h.log" 2>&1 || true
}

jobs="${FUZZ_JOBS:-1}"
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_one "$h" &
done
wait

echo "harness               executions  corpus  findings"
for h in "${harnesses[@]}"; do
  log="$build/$h.log"
  execs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" 2>/dev/null | awk '{print $2}' | tail -1 || true)"
  # Fork mode prints no final stats; its last "#N: cov: ..." line counts the executions.
  [ -n "$execs" ] || execs="$(grep -o '^#[0-9]*: cov' "$log" 2>/dev/null | tail -1 | tr -dc 0-9 || true)"
  corpus="$(ls "$build/corpus/$h" 2>/dev/null | wc -l)"
  findings="$(ls "$build/findings/$h" 2>/dev/null | wc -l)"
  printf '%-20s %12s %7s %9s\n' "$h" "${execs:-?}" "$corpus" "$findings"
  for f in "$build/findings/$h"/*; do
    if [ -e "$f" ]; then echo "  finding: $f (log: $log)"; fi
  done
done
