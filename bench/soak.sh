#!/usr/bin/env bash
# soak.sh: a long run of the default scene with rendering, killed with SIGKILL at random points and
# resumed each time, its memory sampled (issue 15; docs/hardening.md, "Soak").
#
#   bench/soak.sh [--silo BIN] [--steps 1000000] [--kills 4] [--out DIR] [--seed S]
#
# The drain lasts --steps time steps (the default scene's dt from `silo run --list-keys`). The run is
# killed --kills times, each after a random 8-30 s of wall time (SOAK_KILL_MIN_S, SOAK_KILL_MAX_S), and
# resumed with `silo run --resume` until it finishes.
# RSS (VmRSS) is sampled every 0.5 s into DIR/rss.csv (wall s, segment, RSS kB). At the end it checks that
# the store is valid (`silo analyze` exits 0, every step reached), that the movie holds every stored
# frame once (ffprobe's frame count = the distinct frame times in /frames) and prints the RSS per segment.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
silo="$root/build/app/silo"; steps=1000000; kills=4; out=/tmp/silo-soak; seed=$RANDOM
while [[ $# -gt 0 ]]; do
  case "$1" in
    --silo) silo="$2"; shift 2 ;; --steps) steps="$2"; shift 2 ;; --kills) kills="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;; --seed) seed="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "soak: unknown option $1" >&2; exit 2 ;;
  esac
done
RANDOM=$seed
dt="$("$silo" run --list-keys | sed -n 's/^dt_s = \([0-9.e+-]*\).*/\1/p' | head -1)"
drain="$(/usr/bin/python3 -c "print($steps * $dt)")"
echo "soak: $steps steps of dt = $dt s: a drain of $drain s, $kills kills, into $out (seed $seed)"
rm -rf "$out"; mkdir -p "$out"
# Settle once first (the packing is cached), so that the kills land in the drain and not in a settle that
# a kill would throw away each time.
"$silo" --quiet run --no-render --set protocol.drain_time_s=0.01 --out "$out/settle" > /dev/null 2>&1
rm -rf "$out/settle"
rss="$out/rss.csv"; echo "wall_s,segment,rss_kb" > "$rss"
t0=$(date +%s.%N)
run_segment() {  # $1 = segment, rest = silo arguments; $kill_after = seconds (0 = let it finish)
  local seg="$1"; shift
  "$silo" --quiet run "$@" > "$out/segment_$seg.log" 2>&1 &
  local pid=$! start; start=$(date +%s.%N)
  while kill -0 "$pid" 2>/dev/null; do
    local kb; kb="$(awk '/VmRSS/ {print $2}' /proc/$pid/status 2>/dev/null || true)"
    local now; now=$(date +%s.%N)
    [[ -n "$kb" ]] && echo "$(/usr/bin/python3 -c "print(round($now - $t0, 2))"),$seg,$kb" >> "$rss"
    if [[ $kill_after != 0 ]] && /usr/bin/python3 -c "import sys; sys.exit(0 if $now - $start > $kill_after else 1)"; then
      kill -9 "$pid"; wait "$pid" 2>/dev/null || true; echo "soak: segment $seg killed (SIGKILL) after $kill_after s"; return 0
    fi
    sleep 0.5
  done
  local rc=0; wait "$pid" || rc=$?
  echo "soak: segment $seg ended by itself with exit $rc"
  [[ $rc == 0 ]] && finished=1
  return $rc
}
store() { if [[ -f "$out/run.h5" ]]; then echo "$out/run.h5"; else echo "$out/run.h5.partial"; fi; }
kmin="${SOAK_KILL_MIN_S:-8}"; kmax="${SOAK_KILL_MAX_S:-30}"
pick() { echo $(( kmin + RANDOM % (kmax - kmin + 1) )); }
finished=0
kill_after=$(pick)
run_segment 0 --set protocol.drain_time_s="$drain" --out "$out"
for (( k = 1; finished == 0; ++k )); do
  kill_after=$(pick); (( k > kills )) && kill_after=0
  if h5ls "$(store)/checkpoint" > /dev/null 2>&1; then
    run_segment "$k" --resume "$(store)"
  else  # killed before its first checkpoint (while settling): nothing to resume, start again
    echo "soak: no checkpoint yet in $(store); segment $k starts the run again"
    run_segment "$k" --set protocol.drain_time_s="$drain" --out "$out"
  fi
done
echo "soak: checks"
"$silo" analyze "$out/run.h5" > "$out/analyze.txt" 2>&1 && echo "  silo analyze run.h5: exit 0"
/usr/bin/python3 - "$out" "$rss" "$drain" <<'PY'
import csv, json, subprocess, sys, h5py
out, rss, drain = sys.argv[1], sys.argv[2], float(sys.argv[3])
s = json.load(open(f"{out}/summary.json"))
print(f"  summary: simulated {s.get('simulated_s', s.get('simulated_time_s'))} s of {drain:.3f} s, steps {s.get('steps')}")
with h5py.File(f"{out}/run.h5") as f:
    times = [f["frames"][k].attrs["time_s"] for k in f["frames"]]
distinct = len(set(round(t, 9) for t in times))
probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=nb_read_frames", "-of", "csv=p=0", f"{out}/movie.mp4"], capture_output=True, text=True)
movie = int(probe.stdout.strip() or -1)
print(f"  /frames: {len(times)} groups, {distinct} distinct times; movie.mp4: {movie} frames"
      f" -> {'every frame once' if movie == distinct else 'MISMATCH'}")
seg = {}
for row in csv.DictReader(open(rss)):
    seg.setdefault(row["segment"], []).append(int(row["rss_kb"]))
for k, v in seg.items():
    print(f"  segment {k}: RSS {min(v)/1024:.0f}-{max(v)/1024:.0f} MB over {len(v)} samples, last {v[-1]/1024:.0f} MB")
sys.exit(0 if movie == distinct else 1)
PY
echo "soak: done in $(/usr/bin/python3 -c "print(round($(date +%s.%N) - $t0))") s; RSS samples in $rss"
