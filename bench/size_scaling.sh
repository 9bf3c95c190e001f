#!/usr/bin/env bash
# size_scaling.sh: cost per particle-step and memory per particle against the number of particles.
#
#   bench/size_scaling.sh [--silo PATH] [--threads 2] [--steps 300] [--settle 0.2] [--sizes "3000 30000 300000"]
#
# The paper's cross-section (W = 63.1 d, depth 1.1 d, D = 15 d, E = 1e5, G = 1, dt = 1e-4) with the
# silo made taller in proportion to N (H = 700 d at 30,000), so every size has the same packing.
# Settling is cut short (protocol.settle_max_time_s, default 0.2 s): the lattice is already a dense
# packing with the same contacts per particle, and a full settle of 300,000 spheres takes an hour.
# Prints particle-steps/s, ns per particle-step per thread, and the process's peak memory; writes
# bench/results/size_scaling-<date>.json.
set -euo pipefail
cd "$(dirname "$0")/.."
silo=build/app/silo threads=2 steps=300 settle=0.2 sizes="3000 30000 300000"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --silo) silo="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --settle) settle="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    -h|--help) sed -n 2,12p "$0"; exit 0 ;;
    *) echo "size_scaling.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p bench/results
out="bench/results/size_scaling-$(date -u +%Y%m%d-%H%M%S).json"
echo "[" > "$out"
first=1
printf '%-10s %-8s %-14s %-22s %-12s\n' particles H_m "p-steps/s" "ns/(p-step) per thread" "peak MB"
for n in $sizes; do
  h=$(python3 -c "print(round(700.0 * $n / 30000, 3))")
  j=$("$silo" --quiet bench assets/scenes/paper.toml --set N="$n" --set H="$h" --set protocol.settle_max_time_s="$settle" \
        --steps "$steps" --warmup 50 --threads "$threads" --json)
  [[ $first == 1 ]] || echo "," >> "$out"
  first=0
  echo "$j" >> "$out"
  echo "$j" | python3 -c "
import json, sys
j = json.load(sys.stdin)
r = j['particle_steps_per_s']
print('%-10d %-8s %-14.3e %-22.1f %-12.0f' % (j['particles'], '$h', r, 1e9 * j['threads'] / r if j['threads'] else 1e9 / r, j['peak_rss_bytes'] / 1e6))"
done
echo "]" >> "$out"
echo "wrote $out"
