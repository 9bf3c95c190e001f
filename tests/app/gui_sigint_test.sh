#!/usr/bin/env bash
# Ctrl-C in silo gui closes the window and ends within a few seconds with exit 130 and a line that says
# so (before, SIGINT killed it at once, or it did not exit within 10 s).
set -uo pipefail
silo="$1"; scene="$2"
out=$(mktemp)
xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "$silo" -q gui "$scene" > "$out" 2>&1 &
xpid=$!
pid=""
for _ in $(seq 1 100); do   # the window up (settled from the cache: about a second)
  pid=$(pgrep -P "$xpid" -x silo | head -1)
  [[ -n "$pid" ]] && grep -q . /proc/"$pid"/status 2>/dev/null && break
  sleep 0.1
done
[[ -n "$pid" ]] || { echo "FAIL: silo gui did not start"; cat "$out"; kill "$xpid" 2>/dev/null; exit 1; }
sleep 3
t0=$(date +%s%N)
kill -INT "$pid"
for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then echo "FAIL: still running 10 s after SIGINT"; kill -9 "$pid"; exit 1; fi
wait "$xpid"; code=$?
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
grep -q "silo gui: interrupted; the window closed" "$out" || { echo "FAIL: no interruption line"; cat "$out"; exit 1; }
[[ $code -eq 130 ]] || { echo "FAIL: exit $code, expected 130"; cat "$out"; exit 1; }
echo "ok: exit 130 ${ms} ms after SIGINT"
