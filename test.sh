#!/usr/bin/env bash
# Installs what is missing, builds Release into build/ and runs every test; then runs the same suite once more
# in an address+undefined sanitizer build (build-asan/), and the solver's tests on several threads in a thread
# sanitizer build (build-tsan/, only what they need). QL_SKIP_SANITIZE=1 skips both sanitizer passes,
# QL_SKIP_TSAN=1 the thread sanitizer's alone.
set -euo pipefail
source "$(dirname "$0")/scripts/common.sh"
cd "$QL_ROOT"
ql_ensure_packages
ql_build build Release
ql_say "running the tests (Release)"
(cd build && ctest --output-on-failure -j "$QL_JOBS")
if [ "${QL_SKIP_SANITIZE:-0}" != "1" ]; then
  ql_build build-asan RelWithDebInfo -DQUADLAYOUT_SANITIZE=ON -DQUADLAYOUT_BUILD_BENCHMARKS=OFF
  ql_say "running the tests again under AddressSanitizer + UBSan"
  export LSAN_OPTIONS="suppressions=$QL_ROOT/tests/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # The project's code (algo, ui, the fuzz test of mesh input) with leak checks; the tests that load Mesa
  # (OSMesa/llvmpipe, GLX under Xvfb) without:
  # Mesa's dlopen'ed drivers leak unnamed allocations and LeakSanitizer's tracer can crash on llvmpipe threads.
  (cd build-asan && ASAN_OPTIONS="detect_leaks=1:abort_on_error=0" ctest --output-on-failure -j "$QL_JOBS" -L 'algo|ui|fuzz')
  (cd build-asan && ASAN_OPTIONS="detect_leaks=0:abort_on_error=0" ctest --output-on-failure -j "$QL_JOBS" -L 'render|gui')
  if [ "${QL_SKIP_TSAN:-0}" != "1" ]; then
    QL_BUILD_TARGETS=test_tsan ql_build build-tsan RelWithDebInfo -DQUADLAYOUT_TSAN=ON -DQUADLAYOUT_BUILD_BENCHMARKS=OFF
    ql_say "running the solver's tests on several threads under ThreadSanitizer"
    (cd build-tsan && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
      ctest --output-on-failure --no-tests=error -j "$QL_JOBS" -L tsan)
  fi
fi
ql_say "all tests passed"
