#!/usr/bin/env bash
# collision.sh: table of LAMMPS single-contact numbers (restitution, static overlap) for docs/bench.md.
# Usage: bench/lammps/collision.sh [E=1e5] [G=1]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
E="${1:-1e5}"; G="${2:-1}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
run() { lmp -in "$here/collision.in" -log none -screen none -var E "$E" "$@" >/dev/null 2>&1 || true; }
one() { lmp -in "$here/collision.in" -log none -var E "$E" "$@" 2>&1 | grep '^RESULT' || echo "FAILED: $*"; }
for v in 0.1 1 3; do
  one -var mode pp -var v "$v"
  one -var mode wall -var v "$v"
  one -var mode wall -var v "$v" -var wallmodel raw
  one -var mode region -var v "$v"
  one -var mode corner -var v "$v"
  one -var mode corner45 -var v "$v"
done
one -var mode rest -var G "$G"
one -var mode rest -var G "$G" -var wallmodel raw
one -var mode restpp -var G "$G"
