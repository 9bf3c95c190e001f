#!/usr/bin/env bash
# ab.sh: is engine B faster than engine A? Alternating `silo bench` runs of two binaries, so that the
# host's changing speed (shared machines) falls on both alike.
#
#   bench/ab.sh A_BINARY B_BINARY [--repeats 5] [--steps 1500] [--threads 2] [--scene SCENE.toml]
#
# Keep a copy of the binary before a change (cp build/app/silo /tmp/silo_before), rebuild, then
#   bench/ab.sh /tmp/silo_before build/app/silo
# Prints, per binary, the median and the best particle-steps/s and, per phase, the smallest time of the
# repeats (the least disturbed), and the ratio of the medians B / A. Both binaries load the same cached
# settled packing when their engines agree on it (otherwise each settles once, before its first run).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 2 ]] || { sed -n 2,11p "$0" | sed 's/^# \{0,1\}//'; exit 2; }
a="$1"; b="$2"; shift 2
repeats=5 steps=1500 threads=2 scene=assets/scenes/paper.toml
while [[ $# -gt 0 ]]; do
  case "$1" in
    --repeats) repeats="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --scene) scene="$2"; shift 2 ;;
    *) echo "ab.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
for bin in "$a" "$b"; do [[ -x "$bin" ]] || { echo "ab.sh: $bin is not an executable" >&2; exit 2; }; done
python3 - "$a" "$b" "$repeats" "$steps" "$threads" "$scene" <<'EOF'
import json, subprocess, sys
a, b, repeats, steps, threads, scene = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5], sys.argv[6]
runs = {a: [], b: []}
for r in range(repeats):
    for binary in (a, b):
        out = subprocess.run([binary, "--quiet", "bench", scene, "--steps", steps, "--threads", threads, "--json"],
                             capture_output=True, text=True, check=True).stdout
        d = json.loads(out)
        runs[binary].append(d)
        print(f"run {r + 1} {'AB'[binary == b]}: {d['particle_steps_per_s']:.4g} particle-steps/s", flush=True)
def median(v):
    v = sorted(v)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
med = {}
for name, binary in (("A", a), ("B", b)):
    rates = [d["particle_steps_per_s"] for d in runs[binary]]
    med[name] = median(rates)
    phases = {k: min(d["phases_s"][k] for d in runs[binary]) for k in runs[binary][0]["phases_s"]}
    print(f"{name} {binary}: median {med[name]:.4g}, best {max(rates):.4g} particle-steps/s; smallest phase times (s): "
          + ", ".join(f"{k} {v:.3f}" for k, v in phases.items()))
print(f"B / A (medians) = {med['B'] / med['A']:.3f}")
EOF
