#!/bin/bash
# discharge_side_by_side.sh: a scene's discharge in silo and in LAMMPS from the same settled packing.
# silo settles SCENE (or the cache has it) and exports the packing (silo bench --export-lammps); silo
# drains it (silo run, no frames) and LAMMPS drains the export with silo's time step: a flat silo with
# bench/lammps/settle.in (init = data: the floor as two blocks y in [-1, 0] beside the outlet), a
# hopper with bench/lammps/hopper.in (fix wall/gran/region on two prisms for the wedge). Both rates are
# least-squares slopes of the exits against time after --skip seconds, from exit counts every 0.05 s
# (the LAMMPS log's drain rows; run.h5's exit times for silo).
# Usage: bench/discharge_side_by_side.sh [--scene SCENE.toml] [--drain 8] [--skip 1] [--np 2] [--silo PATH]
#                                        [--out DIR] [--set KEY=VALUE ...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"; root="$(dirname "$here")"
scene="$root/assets/scenes/default.toml"; drain=8; skip=1; np=2; silo=""; out=""; sets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scene) scene="$2"; shift 2 ;;
    --drain) drain="$2"; shift 2 ;;
    --skip) skip="$2"; shift 2 ;;
    --np) np="$2"; shift 2 ;;
    --silo) silo="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) echo "discharge_side_by_side.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ -z "$silo" ]]; then
  if [[ -x "$root/build/app/silo" ]]; then silo="$root/build/app/silo"; else silo="$(command -v silo)"; fi
fi
command -v lmp >/dev/null || { echo "discharge_side_by_side.sh: LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 2; }
out="${out:-$(mktemp -d /tmp/discharge-sbs.XXXXXX)}"; mkdir -p "$out"
py="$(command -v /usr/bin/python3 || command -v python3)"

# the settled packing, its time step and the scene's numbers
"$silo" bench "$scene" "${sets[@]}" --steps 1 --warmup 0 --json --export-lammps "$out/packing.data" > "$out/bench.json"
dt="$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['dt_s'])" "$out/bench.json")"
read -r W H depth D E G theta < <("$silo" scene show "$scene" "${sets[@]}" | "$py" -c "
import sys, tomllib; s = tomllib.loads(sys.stdin.read())
print(s['silo']['width_m'], s['silo']['height_m'], s['silo']['depth_m'], s['silo']['outlet_width_m'],
      s['particles']['youngs_modulus_pa'], s['gravity']['g'], s['silo'].get('hopper_half_angle_deg', 0))")

echo "$(basename "$scene"): W = $W m, H = $H m, D = $D m, E = $E Pa, G = $G g, hopper theta = $theta deg, dt = $dt s, drain $drain s"
t0=$(date +%s.%N)
"$silo" run "$scene" "${sets[@]}" --no-render --set protocol.drain_time_s="$drain" --out "$out/silo" > "$out/silo.log" 2>&1
t1=$(date +%s.%N)
vars=(-var dir "$here/lammps" -var data "$out/packing.data" -var dt "$dt" -var T "$drain"
      -var W "$W" -var H "$H" -var depth "$depth" -var D "$D" -var E "$E" -var G "$G")
if "$py" -c "import sys; sys.exit(0 if float(sys.argv[1]) > 0 else 1)" "$theta"; then
  input="$here/lammps/hopper.in"; vars+=(-var theta "$theta")
else
  input="$here/lammps/settle.in"; vars+=(-var init data)
fi
mpirun --allow-run-as-root -np "$np" lmp -in "$input" -log "$out/lammps.log" -screen none "${vars[@]}"
t2=$(date +%s.%N)

"$py" - "$out" "$skip" "$drain" <<'PY'
import json, sys
import h5py, numpy as np
out, skip, drain = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
def fit(t, n):
    m = t >= skip
    A = np.vstack([t[m], np.ones(m.sum())]).T
    (rate, c), *_ = np.linalg.lstsq(A, n[m], rcond=None)
    r = n[m] - A @ np.array([rate, c])
    err = np.sqrt((r @ r) / max(m.sum() - 2, 1) / ((t[m] - t[m].mean()) ** 2).sum())
    return rate, err
with h5py.File(f"{out}/silo/run.h5", "r") as f:
    exits = np.sort(f["discharge/time"][:])
grid = np.arange(0.0, drain + 1e-9, 0.05)
rate_s, err_s = fit(grid, np.searchsorted(exits, grid, side="right").astype(float))
rows = []
on = False
for line in open(f"{out}/lammps.log"):
    if line.startswith("DRAIN start"): on = True; continue
    p = line.split()
    if on and len(p) == 6 and p[0].isdigit(): rows.append((float(p[1]), float(p[3])))
t = np.array([r[0] for r in rows]); n = np.array([r[1] for r in rows]); t -= t[0]
rate_l, err_l = fit(t, n)
summary = json.load(open(f"{out}/silo/summary.json"))
print(f"silo:   {rate_s:.2f} +- {err_s:.2f} /s (exits after {skip} s; summary.json: {summary['discharge']['rate_per_s']:.2f} /s), {len(exits)} out in {drain} s")
print(f"LAMMPS: {rate_l:.2f} +- {err_l:.2f} /s, {int(n[-1])} out in {t[-1]:.2f} s")
print(f"silo / LAMMPS = {rate_s / rate_l:.4f} ({100 * (rate_s / rate_l - 1):+.1f} %)")
PY
echo "wall: silo run $(echo "$t1 - $t0" | bc) s, LAMMPS -np $np $(echo "$t2 - $t1" | bc) s; files in $out"
