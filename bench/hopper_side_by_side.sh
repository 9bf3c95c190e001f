#!/bin/bash
# hopper_side_by_side.sh: the hopper scene's discharge in silo and in LAMMPS from the same settled packing
# (issue 12): bench/discharge_side_by_side.sh on assets/scenes/hopper.toml.
# Usage: bench/hopper_side_by_side.sh [--drain 8] [--skip 1] [--np 2] [--silo PATH] [--out DIR] [--set KEY=VALUE ...]
here="$(cd "$(dirname "$0")" && pwd)"
exec "$here/discharge_side_by_side.sh" --scene "$(dirname "$here")/assets/scenes/hopper.toml" "$@"
