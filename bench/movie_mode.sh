#!/usr/bin/env bash
# movie_mode.sh: what drawing a run costs the simulation. Alternating `silo run` of one scene with
# --no-render and with its default outputs (movie, PNG frames, VTK files), so that the host's changing
# speed falls on both alike; the settled packing comes from the cache (the first run settles it).
#
#   bench/movie_mode.sh [--silo PATH] [--repeats 3] [--scene default|SCENE.toml] [--set key=value]...
#
# Prints, per run, the drain wall time (summary.json drain_wall_time_s: from the opening to the last
# step, the quantity issue 17 judges) and the whole wall time, the threads the run chose and the
# render's medians; then the medians and the slowdown (movie / no-render - 1) of both.
#   bench/movie_mode.sh                                   # the default scene (10 s drain, 101 frames)
#   bench/movie_mode.sh --scene assets/scenes/paper.toml --set protocol.drain_time_s=1
set -euo pipefail
cd "$(dirname "$0")/.."
silo=build/app/silo repeats=3 scene=default sets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --silo) silo="$2"; shift 2 ;;
    --repeats) repeats="$2"; shift 2 ;;
    --scene) scene="$2"; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    -h|--help) sed -n 2,12p "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "movie_mode.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ -x "$silo" ]] || { echo "movie_mode.sh: $silo is not an executable (build first: make build)" >&2; exit 2; }
scene_arg=()
[[ "$scene" != default ]] && scene_arg=("$scene")
tmp=$(mktemp -d /tmp/silo_movie_mode.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
python3 - "$silo" "$repeats" "$tmp" "${scene_arg[@]}" -- "${sets[@]}" <<'PY'
import json, subprocess, sys
silo, repeats, tmp = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rest = sys.argv[4:]
split = rest.index("--")
scene, sets = rest[:split], rest[split + 1:]
def run(mode, k):
    out = f"{tmp}/{mode}{k}"
    cmd = [silo, "--quiet", "run", *scene, *sets, "--out", out] + (["--no-render"] if mode == "plain" else [])
    subprocess.run(cmd, check=True)
    return json.load(open(f"{out}/summary.json"))
subprocess.run([silo, "--quiet", "run", *scene, *sets, "--no-render", "--out", f"{tmp}/warm",
                "--set", "protocol.drain_time_s=0.01"], check=True)  # settle (or load) the packing once
res = {"plain": [], "movie": []}
for k in range(repeats):
    for mode in ("plain", "movie"):
        s = run(mode, k)
        res[mode].append(s)
        r = s.get("render", {})
        extra = (f"; draw {1e3 * r['draw_median_s']:.1f} ms, PNG {1e3 * r['png_encode_median_s']:.1f} ms, "
                 f"pipe {1e3 * r['movie_write_median_s']:.1f} ms, ffmpeg CPU {1e3 * r.get('movie_encoder_cpu_per_frame_s', 0):.1f} ms"
                 f" per frame, VTP {1e3 * s.get('vtk', {}).get('frame_write_median_s', 0):.1f} ms") if r else ""
        print(f"run {k + 1} {mode:5s}: drain {s['drain_wall_time_s']:.2f} s, wall {s['wall_time_s']:.2f} s, "
              f"{s.get('threads', {}).get('simulation', '?')} sim threads{extra}", flush=True)
def median(v):
    v = sorted(v)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
for key in ("drain_wall_time_s", "wall_time_s"):
    p = median([s[key] for s in res["plain"]])
    m = median([s[key] for s in res["movie"]])
    print(f"{key}: no-render {p:.2f} s, movie {m:.2f} s, slowdown {100 * (m / p - 1):+.1f} % (medians of {repeats})")
frames = res["movie"][0].get("frames_drawn", res["movie"][0].get("render", {}).get("frames", "?"))
print(f"frames drawn per movie run: {frames}")
PY
