#!/usr/bin/env bash
# run-fuzzers.sh BUILD_DIR [SECONDS]: runs each libFuzzer target of fuzz/ on its seed corpus
# (fuzz/corpus/<target>/, and assets/scenes/ for the scene reader) and prints the executions run.
# A crash, a sanitizer report, a leak, a hang or an out-of-memory fails (exit 1), prints the report and
# leaves the input in BUILD_DIR/fuzz-artifacts/ (reproduce: BUILD_DIR/fuzz/fuzz_<target> that-file).
#
# FUZZ_SEED (default 1) makes the campaign reproducible: a fixed seed and a fixed number of inputs per
# target (about a minute each here), so that CI fails on a change of the code and never on luck.
# FUZZ_SEED=0 is a random campaign bounded only by SECONDS per target (default 60): the way to look for
# new findings (`make fuzz FUZZ_SEED=0 FUZZ_SECONDS=3600`). SECONDS also caps a fixed campaign.
# No sanitizer report is suppressed: one from inside HDF5 on a damaged file kills the child process that
# reads it first (app/store/store_probe.h), so the file is refused and never read in process. docs/hardening.md.
set -uo pipefail
build="$1"; seconds="${2:-60}"; seed="${FUZZ_SEED:-1}"
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$build/fuzz-artifacts"
# Leaks on HDF5's own error paths (and the other libraries' lifetime allocations) by library: scripts/lsan.supp.
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
declare -A runs=([scene]=60000 [checkpoint]=150000 [store]=1500)
failed=0
for target in scene checkpoint store; do
  corpus="$build/fuzz-corpus/$target"
  seeds=("$root/fuzz/corpus/$target")
  [[ $target == scene ]] && seeds+=("$root/assets/scenes" "$root/tests/app/scenes")
  if [[ $seed == 0 ]]; then
    mkdir -p "$corpus"; budget=(-max_total_time="$seconds"); what="in $seconds s, random seed"
  else
    # A fixed campaign starts from the seeds alone: a corpus grown by earlier runs would change it.
    rm -rf "$corpus"; mkdir -p "$corpus"
    budget=(-seed="$seed" -runs="${runs[$target]}" -max_total_time="$seconds"); what="with seed $seed"
  fi
  log="$build/fuzz-$target.log"
  "$build/fuzz/fuzz_$target" "${budget[@]}" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-artifacts/$target-" "$corpus" "${seeds[@]}" > "$log" 2>&1
  rc=$?
  done_runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$')"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1)"
  if [[ $rc -eq 0 ]]; then
    echo "fuzz_$target: ${done_runs:-?} executions $what, $cov, no crash"
  else
    echo "fuzz_$target: FAILED (exit $rc) after ${done_runs:-?} executions $what; the input is in $build/fuzz-artifacts/, the first report:" >&2
    grep -v '^#[0-9]' "$log" | grep -m1 -A24 -E "ERROR|runtime error|CHECK failed|deadly signal" >&2
    grep -E "Test unit written" "$log" >&2
    failed=1
  fi
done
exit $failed
