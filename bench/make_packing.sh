#!/usr/bin/env bash
# make_packing.sh: regenerate a settled silo packing in LAMMPS (bench/lammps/settle.in) as a data file
# for flow.in / side_by_side.sh, when silo's own --export-lammps is not available.
#   bench/make_packing.sh [--N 30000] [--W 63.1] [--H 700] [--D 15] [--E 1e5] [--G 1] [--init lattice]
#                         [--np 2] [--T 0] [--out bench/results/paper_E1e5_G1_D15]
# Writes OUT.data (settled, plug still in: flow.in opens it) and OUT.log; T > 0 also drains for T s.
# The paper's scene from a hexagonal start takes about 10 min of 2 cores (see docs/bench.md).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
N=30000; W=63.1; H=700; D=15; E=1e5; G=1; init=lattice; np=2; T=0; out=""; seed=12345
while [[ $# -gt 0 ]]; do
  case "$1" in
    --N|--W|--H|--D|--E|--G|--init|--np|--T|--out|--seed) k="${1#--}"; printf -v "$k" '%s' "$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 1 ;;
  esac
done
[[ -z "$out" ]] && out="$here/results/paper_E${E}_G${G}_D${D}_N${N}_${init}"
mkdir -p "$(dirname "$out")"
mpirun --allow-run-as-root -np "$np" lmp -in "$here/lammps/settle.in" -log "$out.log" -screen none \
  -var dir "$here/lammps" -var N "$N" -var W "$W" -var H "$H" -var D "$D" -var E "$E" -var G "$G" \
  -var init "$init" -var seed "$seed" -var T "$T" -var out "$out"
grep -E "^(SETTLE|SETTLED|DRAIN)" "$out.log" || true
echo "wrote $out.data"
