#!/usr/bin/env bash
# run-fuzzers.sh BUILD_DIR [SECONDS]: runs each libFuzzer target of fuzz/ for SECONDS (default 60) on its
# seed corpus (fuzz/corpus/<target>/, and assets/scenes/ for the scene reader), and prints the executions
# run. A crash, a sanitizer report, a leak or an out-of-memory fails (exit 1) and leaves the input in
# BUILD_DIR/fuzz-artifacts/ (reproduce: BUILD_DIR/fuzz/fuzz_<target> that-file). docs/hardening.md.
set -uo pipefail
build="$1"; seconds="${2:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$build/fuzz-artifacts"
export ASAN_OPTIONS="suppressions=$root/fuzz/asan.supp${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
# Leaks on HDF5's own error paths (and the other libraries' lifetime allocations) by library: scripts/lsan.supp.
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
failed=0
for target in scene checkpoint store; do
  corpus="$build/fuzz-corpus/$target"
  mkdir -p "$corpus"
  seeds=("$root/fuzz/corpus/$target")
  [[ $target == scene ]] && seeds+=("$root/assets/scenes" "$root/tests/app/scenes")
  log="$build/fuzz-$target.log"
  "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-artifacts/$target-" "$corpus" "${seeds[@]}" > "$log" 2>&1
  rc=$?
  runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1)"
  if [[ $rc -eq 0 ]]; then
    echo "fuzz_$target: ${runs:-?} executions in $seconds s, $cov, no crash"
  else
    echo "fuzz_$target: FAILED (exit $rc) after ${runs:-?} executions; the input is in $build/fuzz-artifacts/, the log:" >&2
    grep -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" | head -20 >&2
    failed=1
  fi
done
exit $failed
