#!/usr/bin/env bash
# side_by_side.sh: silo against LAMMPS on the same settled silo, flow phase, same steps and cores.
#
#   bench/side_by_side.sh [--scene SCENE.toml] [--set key=value]... [--steps 10000] [--warmup 500]
#                         [--repeats 3] [--np 2] [--silo PATH] [--data FILE.data] [--lammps-only]
#                         [--E 1e5] [--G 1] [--D 15] [--W 63.1] [--H 700] [--depth 1.1] [--dt 1e-4]
#
# Ours:   silo bench SCENE --steps N --threads NP --json --export-lammps FILE.data
#         (it settles or loads the cached packing, writes it with the plug removed as a LAMMPS
#         atom_style sphere data file and prints JSON with particle_steps_per_s, particles, steps).
# LAMMPS: mpirun -np NP lmp -in bench/lammps/flow.in -var data FILE.data -var steps N ... (same E, G, D,
#         W, H, depth, dt, read from the scene file (default assets/scenes/default.toml when no scene is
#         given) and --set overrides, then --E ... options; same warm-up steps before the timed steps).
# Each engine runs R times, alternating ours / LAMMPS; medians are compared. Writes
# bench/results/side_by_side-<date>.json. --data FILE runs LAMMPS on a given packing (no silo needed);
# --lammps-only skips our engine.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
scene=""; steps=10000; warmup=500; repeats=3; np=2; silo=""; data=""; lammps_only=0; sets=()
E=1e5; G=1; D=15; W=63.1; H=700; depth=1.1; dt=1e-4
set_scene=()   # values given on the command line win over silo's JSON

usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scene) scene="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --set) sets+=("$2"); shift 2 ;;
    --repeats) repeats="$2"; shift 2 ;;
    --np|--threads) np="$2"; shift 2 ;;
    --silo) silo="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --lammps-only) lammps_only=1; shift ;;
    --E|--G|--D|--W|--H|--depth|--dt) k="${1#--}"; printf -v "$k" '%s' "$2"; set_scene+=("$k"); shift 2 ;;
    -h|--help) usage 0 ;;
    *) echo "unknown option $1" >&2; usage 1 ;;
  esac
done

command -v lmp >/dev/null || { echo "lmp not found (apt-get install -y lammps)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "python3 is needed to parse JSON" >&2; exit 1; }
if [[ $lammps_only -eq 0 ]]; then
  if [[ -z "$silo" ]]; then
    if [[ -x "$root/build/app/silo" ]]; then silo="$root/build/app/silo"
    else silo="$(command -v silo || true)"; fi
  fi
  [[ -n "$silo" && -x "$silo" ]] || { echo "silo binary not found (use --silo PATH or --lammps-only --data FILE)" >&2; exit 1; }
fi

work="$(mktemp -d /tmp/side_by_side.XXXXXX)"
trap 'rm -rf "$work"' EXIT
# run a private copy of silo: a rebuild during the repeats must not change the binary (or its
# settled-packing cache key) between runs
if [[ $lammps_only -eq 0 ]]; then cp "$silo" "$work/silo"; silo="$work/silo"; fi
[[ -z "$data" ]] && data="$work/settled.data"
[[ $lammps_only -eq 1 && ! -f "$data" ]] && { echo "--lammps-only needs --data FILE" >&2; exit 1; }

run_ours() {  # $1 = index; prints the JSON file path
  local out="$work/ours_$1.json" extra=() kv
  for kv in "${sets[@]}"; do extra+=(--set "$kv"); done
  [[ "$1" -eq 1 && ! -s "$data" ]] && extra=(--export-lammps "$data")
  # shellcheck disable=SC2086
  "$silo" bench ${scene:+"$scene"} --steps "$steps" --warmup "$warmup" --threads "$np" --json -q "${extra[@]}" \
    > "$out" 2> "$work/ours_$1.err" \
    || { echo "silo bench failed:" >&2; cat "$work/ours_$1.err" >&2; exit 1; }
  # keep only the JSON object (last {...} block) in case the program logs to stdout
  python3 - "$out" <<'PY'
import json, sys, re
t = open(sys.argv[1]).read()
i = t.find("{")
obj = json.loads(t[i:t.rfind("}") + 1])
json.dump(obj, open(sys.argv[1], "w"))
PY
  echo "$out"
}

scene_from_toml() {  # E, G, D, W, H, depth, dt from the scene file and --set, unless given as options
  local file="$scene" vals
  [[ -z "$file" && -f "$root/assets/scenes/default.toml" ]] && file="$root/assets/scenes/default.toml"
  vals="$(python3 - "$file" "${sets[@]}" <<'PY'
import sys
try:
    import tomllib
except ImportError:
    tomllib = None
path, sets = sys.argv[1], sys.argv[2:]
flat = {}
def walk(o, pre=""):
    for k, v in o.items():
        if isinstance(v, dict):
            walk(v, pre + k + ".")
        else:
            flat[pre + k] = v
if path and tomllib:
    walk(tomllib.load(open(path, "rb")))
for kv in sets:
    k, _, v = kv.partition("=")
    flat[k.strip()] = v.strip()
keys = {"E": ["particles.youngs_modulus_pa", "E"], "G": ["gravity.g", "G"],
        "D": ["silo.outlet_width_m", "D"], "W": ["silo.width_m", "W"], "H": ["silo.height_m", "H"],
        "depth": ["silo.depth_m", "depth"], "dt": ["time.dt_s", "dt"]}
for name, cands in keys.items():
    for c in cands:
        if c in flat:
            print(f"{name}={flat[c]}")
PY
)"
  local kv k v
  for kv in $vals; do
    k="${kv%%=*}"; v="${kv#*=}"
    [[ " ${set_scene[*]-} " == *" $k "* ]] || printf -v "$k" '%s' "$v"
  done
}

run_lammps() {  # $1 = index; prints "loop_s steps atoms_end mean start"
  local log="$work/lammps_$1.log"
  mpirun --allow-run-as-root -np "$np" lmp -in "$here/lammps/flow.in" -log none -var dir "$here/lammps" \
    -var data "$data" -var steps "$steps" -var E "$E" -var G "$G" -var D "$D" -var W "$W" -var H "$H" \
    -var depth "$depth" -var dt "$dt" -var warmup "$warmup" > "$log" 2>&1 || { echo "LAMMPS failed:" >&2; tail -20 "$log" >&2; exit 1; }
  local loop mean start cpu
  loop="$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on [0-9]* procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$log" | tail -1)"
  mean="$(sed -n 's/^FLOW_RESULT.*particles_mean \([0-9.]*\).*/\1/p' "$log")"
  start="$(sed -n 's/^FLOW_RESULT particles_start \([0-9]*\).*/\1/p' "$log")"
  cpu="$(sed -n 's/^\([0-9.]*\)% CPU use with.*/\1/p' "$log" | tail -1)"
  [[ -n "$loop" && -n "$mean" ]] || { echo "could not parse LAMMPS output" >&2; tail -20 "$log" >&2; exit 1; }
  cp "$log" "$here/results/lammps_flow_last_$1.log" 2>/dev/null || true
  echo "$loop $mean $start ${cpu:-0}"
}

mkdir -p "$here/results"
scene_from_toml
echo "scene for LAMMPS: E=$E G=$G D=$D W=$W H=$H depth=$depth dt=$dt, warm-up $warmup + $steps timed steps, np $np" >&2
ours_files=(); lammps_rows=()
for ((r = 1; r <= repeats; r++)); do
  if [[ $lammps_only -eq 0 ]]; then
    f="$(run_ours "$r")"; ours_files+=("$f")
    echo "ours   #$r: $(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print("%.4g particle-steps/s, %s particles, %s steps" % (j["particle_steps_per_s"], j["particles"], j["steps"]))' "$f")" >&2
  fi
  row="$(run_lammps "$r")"; lammps_rows+=("$row")
  read -r l_loop l_steps l_end l_mean l_start l_cpu <<< "$row"
  echo "LAMMPS #$r: loop $l_loop s, $l_steps steps, atoms start $l_start mean $l_mean end $l_end, ${l_cpu}% CPU, load $(cut -d' ' -f1 /proc/loadavg)" >&2
done

date_tag="$(date -u +%Y%m%d-%H%M%S)"
mkdir -p "$here/results"
out_json="$here/results/side_by_side-$date_tag.json"
python3 - "$out_json" "$steps" "$np" "$repeats" "$E" "$G" "$D" "$W" "$H" "$depth" "$dt" "$data" \
  "${#ours_files[@]}" "${ours_files[@]}" "${lammps_rows[@]}" <<'PY'
import json, statistics, sys, platform, subprocess, datetime
a = sys.argv[1:]
out, steps, np_, repeats = a[0], int(a[1]), int(a[2]), int(a[3])
scene = dict(zip(["E_pa", "G_g", "D_m", "W_m", "H_m", "depth_m", "dt_s"], map(float, a[4:11])))
data = a[11]
n_ours = int(a[12]); ours_files = a[13:13 + n_ours]; lam_rows = a[13 + n_ours:]
ours = [json.load(open(f)) for f in ours_files]
lam = []
for row in lam_rows:
    loop, st, end, mean, start, cpu = row.split()
    loop, st, end, mean, start = float(loop), int(st), int(end), float(mean), int(start)
    lam.append({"loop_time_s": loop, "steps": st, "particles_start": start, "particles_end": end,
                "cpu_use_percent": float(cpu),
                "particles_mean": mean, "particle_steps_per_s": mean * st / loop,
                "particle_steps_per_s_start_count": start * st / loop})
med = lambda xs: statistics.median(xs) if xs else None
lam_ps = med([x["particle_steps_per_s"] for x in lam])
our_ps = med([x["particle_steps_per_s"] for x in ours])
cpu = ""
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip(); break
except OSError:
    pass
res = {"date_utc": datetime.datetime.utcnow().isoformat(timespec="seconds") + "Z",
       "machine": {"host": platform.node(), "cpu": cpu, "cores": __import__("os").cpu_count(),
                   "loadavg_at_end": open("/proc/loadavg").read().split()[:3]},
       "lammps_version": subprocess.run(["sh", "-c", "echo | lmp -h | sed -n 2p"], capture_output=True,
                                         text=True).stdout.strip(),
       "scene": scene, "data_file": data, "steps": steps, "procs_or_threads": np_, "repeats": repeats,
       "lammps": {"runs": lam, "median_particle_steps_per_s": lam_ps,
                  "median_loop_time_s": med([x["loop_time_s"] for x in lam])},
       "ours": {"runs": ours, "median_particle_steps_per_s": our_ps},
       "ratio_ours_over_lammps": (our_ps / lam_ps) if (our_ps and lam_ps) else None}
json.dump(res, open(out, "w"), indent=2)
print()
print(f"scene: E={scene['E_pa']:g} Pa  G={scene['G_g']:g} g  D={scene['D_m']:g} m  W={scene['W_m']:g} m  "
      f"H={scene['H_m']:g} m  depth={scene['depth_m']:g} m  dt={scene['dt_s']:g} s  steps={steps}  np={np_}")
def runs_text(rows):
    return " ".join("%.3g" % x["particle_steps_per_s"] for x in rows)
print("%-8s %24s   %s" % ("engine", "median particle-steps/s", "runs"))
if ours:
    print("%-8s %24.4g   %s" % ("silo", our_ps, runs_text(ours)))
print("%-8s %24.4g   %s" % ("LAMMPS", lam_ps, runs_text(lam)))
if ours and "dt_s" in ours[0] and abs(float(ours[0]["dt_s"]) - scene["dt_s"]) > 1e-15:
    print("WARNING: silo ran dt = %s s, LAMMPS dt = %g s" % (ours[0]["dt_s"], scene["dt_s"]))
if ours and lam and abs(int(ours[0].get("particles", -1)) - lam[0]["particles_end"]) > 0.01 * lam[0]["particles_start"]:
    print("WARNING: silo ends with %s particles, LAMMPS with %d (of %d read): not the same packing or outflow?"
          % (ours[0].get("particles"), lam[0]["particles_end"], lam[0]["particles_start"]))
if res["ratio_ours_over_lammps"]:
    print(f"ratio silo/LAMMPS = {res['ratio_ours_over_lammps']:.3f}")
print(f"wrote {out}")
PY
