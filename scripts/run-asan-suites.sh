#!/usr/bin/env bash
# run-asan-suites.sh BUILD_DIR: the sim, analysis and app GoogleTest suites of an ASan + UBSan build
# (cmake -DSILO_ASAN=ON; make test-asan). The first report of either sanitizer ends its process with an
# error (halt_on_error, -fno-sanitize-recover), which fails the test. LeakSanitizer reports leaks of
# silo's own code; the GL driver's and the libraries' own start-up allocations are suppressed by library
# (scripts/lsan.supp), not globally. docs/hardening.md.
set -uo pipefail
build="$1"
root="$(cd "$(dirname "$0")/.." && pwd)"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export OMP_WAIT_POLICY=passive DISPLAY=
failed=0
for suite in tests/sim/sim_tests tests/analysis/silo_analysis_tests tests/app/test_app_pipeline tests/app/test_app_store \
             tests/app/test_app_cli; do
  start=$(date +%s)
  if "$build/$suite" --gtest_brief=1 > "$build/asan-$(basename "$suite").log" 2>&1; then
    echo "asan: $(basename "$suite") passed ($(( $(date +%s) - start )) s)"
  else
    echo "asan: $(basename "$suite") FAILED; $build/asan-$(basename "$suite").log:" >&2
    grep -E "ERROR: |runtime error|SUMMARY|FAILED|Failure" "$build/asan-$(basename "$suite").log" | head -30 >&2
    failed=1
  fi
done
exit $failed
