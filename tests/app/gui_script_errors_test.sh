#!/usr/bin/env bash
# silo gui's errors under a virtual display: a bad --script is refused before anything starts, and an
# error once the simulation and render threads run (an export onto a folder) stops them and ends with
# the message and exit 2. Both used to abort ("terminate called without an active exception", 134).
set -uo pipefail
silo="$1"; scene="$2"
fail=0
expect() {  # expect SCRIPT WORDS: exit 2 and WORDS in the output
  local out code
  out=$(timeout 120 xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "$silo" -q gui "$scene" --script "$1" 2>&1)
  code=$?
  if [[ $code -ne 2 ]] || ! grep -qF -- "$2" <<<"$out"; then
    echo "FAIL: --script '$1': exit $code, expected 2 and '$2'; output:"; echo "$out"; fail=1
  else
    echo "ok: --script '$1' -> exit 2: $(grep -F -- "$2" <<<"$out" | head -1)"
  fi
}
expect "bogus:1" "unknown step 'bogus:1'"
expect "until:abc" "until needs a time in seconds"
expect "export:/nonexistent/x.png" "the folder /nonexistent does not exist"
expect "click:Open outlet;until:0.1;export:/tmp;quit" "export /tmp failed"
exit $fail
