#!/usr/bin/env bash
# Runs every test: installs what is missing, checks the sources' format (scripts/format.sh),
# builds and runs the suite, then builds it again with -fsanitize=address,undefined and runs it
# there too. Both passes include the replay of the fuzzing corpora (tests/fuzz, fuzz_replay_*),
# the installed program's test (tests/install: Fig. 5.2 from a scratch prefix) and the menu in
# a pseudo-terminal; the Release pass also runs the Python module's tests (tests/python, pytest),
# and after it a design study runs on a one-node Slurm cluster started here (tests/slurm), while
# the sanitizer build compiles.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
jobs="$(nproc)"

echo "== format (.clang-format) =="
bash "$root/scripts/format.sh" --check

echo "== tests (Release) =="
bash "$root/scripts/build.sh" "$root/build/test"
run_suite() {
  ctest --test-dir "$1" --output-on-failure -j"$jobs"
}
run_suite "$root/build/test"

# The cluster test runs while the sanitizer build compiles: its 20 s are nearly all waits for
# Slurm's daemons and scheduler (5 s of CPU), and its own deadlines are minutes, not seconds.
# Its output is shown, and its status checked, once the build is done.
slurm_log="$root/build/test/cluster_test.log"
bash "$root/tests/slurm/cluster_test.sh" "$root/build/test/hexaglide" >"$slurm_log" 2>&1 &
slurm_pid=$!
trap 'wait "$slurm_pid" 2>/dev/null || true' EXIT  # a failed build waits for it to clean up

echo "== building with AddressSanitizer + UndefinedBehaviorSanitizer =="
# -O1 -g1, as AddressSanitizer's documentation advises: line tables are all its reports need,
# and the instrumented build takes half the time of -O2 -g (which made it most of the run).
bash "$root/scripts/build.sh" "$root/build/asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DHEXAGLIDE_SANITIZE=ON -DHEXAGLIDE_BUILD_BENCHMARKS=OFF

echo "== a design study on a one-node Slurm cluster (tests/slurm) =="
slurm_status=0
wait "$slurm_pid" || slurm_status=$?
trap - EXIT
cat "$slurm_log"
[ "$slurm_status" -eq 0 ] || { echo "hexaglide: the cluster test failed (status $slurm_status)" >&2; exit "$slurm_status"; }

echo "== tests (AddressSanitizer + UndefinedBehaviorSanitizer) =="
# Leaks are checked too; the tests that render suppress only libOSMesa's own driver-global
# allocations (tests/render/lsan.supp, set on those tests in CMake).
# intercept_tls_get_addr=0: LeakSanitizer takes the dynamic TLS of a dlopen'ed library (Mesa's)
# for an older glibc's when its address happens to fall on a page boundary plus that header's
# size, then scans a bogus range and its tracer dies with SIGSEGV (google/sanitizers#1322); the
# layout of one build hit it in `fk --compare`. Without it LeakSanitizer does not scan dynamic
# TLS, where a pointer kept only there would be reported as a leak (none is); leaks are found as before.
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  run_suite "$root/build/asan"
