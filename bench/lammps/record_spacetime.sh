#!/usr/bin/env bash
# record_spacetime.sh: a LAMMPS-recorded spacetime field of a silo scene's drain, as an HDF5 file that
# `silo analyze` reads (docs/bench.md, "LAMMPS spacetimes").
#
#   bench/lammps/record_spacetime.sh E DRAIN_S OUT.h5 [--scene assets/scenes/paper.toml] [--silo PATH]
#                                    [--np 2] [--every 1] [--data FILE.data] [--keep DIR] [--max-wall S]
#
# 1. silo's settled packing of the scene at that E: silo bench SCENE --set E=E --steps 1 --warmup 0
#    --export-lammps FILE (settles or loads silo's cached packing; the plug removed, velocities kept);
#    --data FILE uses a given packing instead (no silo needed).
# 2. LAMMPS drains it DRAIN_S seconds (bench/lammps/spacetime.in: model.inc, walls.inc, the scene's
#    G, D, W, H, depth, dt) on --np ranks, with compute chunk/atom bin/1d y (output.bin_height_m, from
#    y = 0 to H) and fix ave/chunk of vy every output.sample_interval_s (1 ms when the scene leaves it
#    to c0), Nrepeat 1: each sample is the instantaneous mean vy per bin, as silo's sampler.
# 3. bench/lammps/chunk_to_h5.py writes OUT.h5: /spacetime/{vy,time,height}, float32, shuffle + gzip,
#    NaN = empty bin, no /scene; root attributes: LAMMPS version, E, G, d, D, density, dt, ...
#    --every K keeps every K-th sample (said in the attribute `decimation`).
# Prints the LAMMPS wall time; --keep DIR keeps the data file, LAMMPS log and chunk file there.
# --max-wall S stops the drain after S s of LAMMPS wall time (fix halt): the file then holds the drain
# that was reached, and its attributes drain_time_s (reached) and requested_drain_time_s say so.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
[[ $# -ge 1 && ( "$1" == -h || "$1" == --help ) ]] && usage 0
[[ $# -ge 3 ]] || usage 1
E="$1"; T="$2"; out="$3"; shift 3
scene="$root/assets/scenes/paper.toml"; silo=""; np=2; every=1; data=""; keep=""; max_wall=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scene) scene="$2"; shift 2 ;;
    --silo) silo="$2"; shift 2 ;;
    --np) np="$2"; shift 2 ;;
    --every) every="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    --max-wall) max_wall="$2"; shift 2 ;;
    -h|--help) usage 0 ;;
    *) echo "unknown option $1" >&2; usage 1 ;;
  esac
done
command -v lmp >/dev/null || { echo "lmp not found (apt-get install -y lammps)" >&2; exit 1; }
/usr/bin/python3 -c 'import numpy, h5py' 2>/dev/null \
  || { echo "Debian's python3-numpy and python3-h5py are needed (scripts/install-deps.sh)" >&2; exit 1; }

# The scene's values (silo's defaults where the file is silent), E from the command line.
read -r G D W H depth dt rho d bin sample <<< "$(/usr/bin/python3 - "$scene" "$E" <<'PY'
import sys, tomllib
s = tomllib.load(open(sys.argv[1], "rb"))
def get(sec, key, default):
    return s.get(sec, {}).get(key, default)
E = float(sys.argv[2])
dt = float(get("time", "dt_s", 1e-4))
if get("time", "dt_rule", "fixed") != "fixed":
    print("record_spacetime: the scene's time.dt_rule is not 'fixed'; LAMMPS uses dt_s =", dt, file=sys.stderr)
rho = float(get("particles", "density_kg_per_m3", 1.0))
sample = float(get("output", "sample_interval_s", 0.0))
if sample <= 0:
    sample = 1e-3  # silo's rule (2 bins per sample at c0) is finer at E = 1e7; 1 ms is the recording's
print(get("gravity", "g", 1.0), get("silo", "outlet_width_m", 15.0), get("silo", "width_m", 63.1),
      get("silo", "height_m", 700.0), get("silo", "depth_m", 1.1), dt, rho,
      get("particles", "diameter_m", 1.0), get("output", "bin_height_m", 1.0), sample)
PY
)"
echo "record_spacetime: E=$E G=$G D=$D W=$W H=$H depth=$depth dt=$dt rho=$rho d=$d bin=$bin m sample=$sample s, drain $T s, np $np" >&2

work="$(mktemp -d /tmp/record_spacetime.XXXXXX)"
trap 'rm -rf "$work"' EXIT
if [[ -z "$data" ]]; then
  if [[ -z "$silo" ]]; then
    if [[ -x "$root/build/app/silo" ]]; then silo="$root/build/app/silo"; else silo="$(command -v silo || true)"; fi
  fi
  [[ -n "$silo" && -x "$silo" ]] || { echo "silo binary not found (--silo PATH, or --data FILE)" >&2; exit 1; }
  data="$work/settled.data"
  echo "record_spacetime: silo's settled packing ($silo bench, cache ${SILO_CACHE_DIR:-default})" >&2
  "$silo" bench "$scene" --set "E=$E" --steps 1 --warmup 0 --threads "$np" --json -q --export-lammps "$data" \
    > "$work/bench.json" 2> "$work/bench.err" || { echo "silo bench failed:" >&2; cat "$work/bench.err" >&2; exit 1; }
  packing="silo bench $(basename "$scene") --set E=$E --export-lammps (silo's settled packing)"
else
  packing="$data"
fi

log="$work/lammps.log"; chunk="$work/vy.chunk"
t0=$(date +%s.%N)
mpirun --allow-run-as-root -np "$np" lmp -in "$here/spacetime.in" -log "$log" -screen none -var dir "$here" \
  -var data "$data" -var T "$T" -var E "$E" -var G "$G" -var D "$D" -var W "$W" -var H "$H" -var depth "$depth" \
  -var dt "$dt" -var bin "$bin" -var sample "$sample" -var out "$chunk" -var max_wall "$max_wall" \
  || { echo "LAMMPS failed:" >&2; tail -20 "$log" >&2; exit 1; }
t1=$(date +%s.%N)
wall=$(/usr/bin/python3 -c "print(f'{$t1 - $t0:.1f}')")
version="$(sed -n 's/^LAMMPS (\(.*\))$/\1/p' "$log" | head -1)"
cpu="$(sed -n 's/^\([0-9.]*\)% CPU use with.*/\1/p' "$log" | tail -1)"
exited="$(sed -n 's/^SPACETIME end exited = \([0-9]*\).*/\1/p' "$log")"
reached="$(sed -n 's/^SPACETIME end exited = [0-9]* t = \([0-9.eE+-]*\) s.*/\1/p' "$log")"
reached="$(/usr/bin/python3 -c "print(f'{float(\"${reached:-$T}\"):.4g}')")"
[[ "$reached" != "$(/usr/bin/python3 -c "print(f'{float($T):.4g}')")" ]] \
  && echo "record_spacetime: stopped by --max-wall $max_wall s at t = $reached s of the $T s asked" >&2
n0="$(sed -n 's/^SPACETIME start N0 = \([0-9]*\).*/\1/p' "$log")"
echo "record_spacetime: LAMMPS $version, $reached s of drain in $wall s wall (${cpu:-?}% CPU, $np ranks), $exited of $n0 particles left" >&2

/usr/bin/python3 "$here/chunk_to_h5.py" "$chunk" "$out" --dt "$dt" --every "$every" \
  --attr "made_by=LAMMPS (${version}), bench/lammps/record_spacetime.sh + spacetime.in" \
  --attr "lammps_version=$version" --attr "youngs_modulus_pa=$E" --attr "gravity_g=$G" \
  --attr "gravity_m_per_s2=$(/usr/bin/python3 -c "print($G*9.8)")" --attr "diameter_m=$d" --attr "outlet_width_m=$D" \
  --attr "density_kg_per_m3=$rho" --attr "poisson_ratio=0.2857142857142857" --attr "restitution=0.66" --attr "friction=0.5" \
  --attr "width_m=$W" --attr "height_m=$H" --attr "depth_m=$depth" --attr "particles=$n0" --attr "dt_s=$dt" \
  --attr "bin_height_m=$bin" --attr "recorded_sample_interval_s=$sample" --attr "drain_time_s=$reached" --attr "requested_drain_time_s=$T" \
  --attr "particles_discharged=$exited" --attr "scene=$(basename "$scene")" --attr "packing=$packing" \
  --attr "lammps_wall_s=$wall" --attr "lammps_ranks=$np" \
  --attr "sampling=fix ave/chunk Nrepeat 1 of vy, compute chunk/atom bin/1d y 0 ${bin} bound y 0 ${H} discard yes"
if [[ -n "$keep" ]]; then
  mkdir -p "$keep"; cp "$log" "$keep/lammps_E${E}.log"; cp "$chunk" "$keep/vy_E${E}.chunk"
  [[ "$data" == "$work/settled.data" ]] && cp "$data" "$keep/settled_E${E}.data"
fi
ls -l "$out" >&2
