#!/usr/bin/env bash
# render_frames.sh: where a frame's milliseconds go, on real frames. Redraws the stored frames of a
# default-scene run (4000 spheres) and a paper-scene run (30,000 spheres, 1 s of drain) with
# `silo render` at 1280x720 and 1920x1080, alone on the machine (no simulation beside it), and prints
# per size and scene the medians of the drawing's parts (discs, spacetime panel, marks, lines, text,
# image), the PNG encode + write, the pipe into ffmpeg, ffmpeg's CPU per frame and the VTP write.
#
#   bench/render_frames.sh [--silo PATH] [--runs DIR]
#
# The runs are made once in DIR (default /tmp/silo_render_frames) and reused; delete DIR to remake them.
set -euo pipefail
cd "$(dirname "$0")/.."
silo=build/app/silo runs=/tmp/silo_render_frames
while [[ $# -gt 0 ]]; do
  case "$1" in
    --silo) silo="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "render_frames.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ -x "$silo" ]] || { echo "render_frames.sh: $silo is not an executable (build first: make build)" >&2; exit 2; }
mkdir -p "$runs"
[[ -f "$runs/default/run.h5" ]] || "$silo" --quiet run --no-render --out "$runs/default"
[[ -f "$runs/paper/run.h5" ]] || "$silo" --quiet run assets/scenes/paper.toml --set protocol.drain_time_s=1 --no-render --out "$runs/paper"
printf '%-8s %-10s %7s | %6s %6s %6s %6s %6s %6s | %6s %6s %7s %6s\n' scene size draw discs panel marks lines text image PNG pipe ffmpeg VTP
for scene in default paper; do
  for size in 1280x720 1920x1080; do
    w=${size%x*} h=${size#*x}
    out="$runs/render_${scene}_${size}"
    rm -rf "$out"
    line=$(env -u DISPLAY "$silo" render "$runs/$scene/run.h5" --out "$out" \
             --set output.frame_width_px="$w" --set output.frame_height_px="$h")
    python3 - "$scene" "$size" "$line" <<'PY'
import re, sys
scene, size, text = sys.argv[1], sys.argv[2], sys.argv[3]
def num(pat):
    m = re.search(pat, text)
    return float(m.group(1)) if m else float("nan")
parts = [num(rf"{p} ([0-9.]+)") for p in ("discs", "panel", "marks", "lines", "text", "image")]
print(f"{scene:8s} {size:10s} {num(r'median draw ([0-9.]+) ms'):7.2f} | " + " ".join(f"{v:6.2f}" for v in parts) +
      f" | {num(r'PNG ([0-9.]+) ms'):6.1f} {num(r'pipe ([0-9.]+) ms'):6.1f} {num(r'ffmpeg CPU ([0-9.]+) ms'):7.1f} {num(r'([0-9.]+) ms per VTP'):6.1f}")
PY
  done
done
echo "(ms per frame, medians; ffmpeg CPU is a mean per frame and includes its start-up, large for the paper run's 11 frames)"
