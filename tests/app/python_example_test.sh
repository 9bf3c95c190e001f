#!/usr/bin/env bash
# docs/python.md's example as a test: a run of the tiny scene, then docs/examples/read_run.py reads its
# run.h5 (h5py, xarray + h5netcdf, a matplotlib PNG) and summary.json and asserts what it reads.
# Usage: python_example_test.sh SILO TINY_SCENE SOURCE_DIR
set -euo pipefail
silo=$1 scene=$2 source_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$silo" run "$scene" --quiet --out "$work/run" --set output.movie=false --set output.png=false
mkdir "$work/plot"
/usr/bin/python3 "$source_dir/docs/examples/read_run.py" "$work/run" "$work/plot"
test -s "$work/plot/spacetime_vy.png"
