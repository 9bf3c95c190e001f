#!/bin/sh
# The real ParaView check (docs/outputs.md): a tiny run, then ParaView's own readers on its frames.pvd and
# spacetime.vti, compared with its run.h5 (tests/app/paraview_open.py). Registered only when CMake finds
# pvpython. Usage: paraview_open_test.sh SILO TINY_SCENE PVPYTHON OUT_DIR
set -eu
silo=$1 scene=$2 pvpython=$3 out=$4
rm -rf "$out"
"$silo" run "$scene" --quiet --out "$out" --set output.movie=false --set output.png=false
exec "$pvpython" --force-offscreen-rendering "$(dirname "$0")/paraview_open.py" "$out"
