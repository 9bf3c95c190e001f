#!/usr/bin/env bash
# silo gui under a virtual display with a scripted interaction: open the outlet, run one simulated
# second, export the frame. Passes when the frame is a PNG of the window's frame size and particles
# have left through the outlet (the discharge count rose from 0).
set -euo pipefail
silo="$1"; scene="$2"; out="$3"
rm -f "$out"
line=$(xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "$silo" gui "$scene" \
         --script "click:Open outlet;until:1.0;export:$out;quit" | grep '^silo gui:')
echo "$line"
[[ -s "$out" ]] || { echo "no exported frame at $out"; exit 1; }
[[ "$(head -c 8 "$out" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] || { echo "not a PNG"; exit 1; }
# PNG IHDR: width and height are big-endian at bytes 16..23; the GUI's frame is 960 x 720.
size=$(od -An -tu1 -j16 -N8 "$out" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')
[[ "$size" == "960 720" ]] || { echo "frame is $size, expected 960 720"; exit 1; }
discharged=$(sed -E 's/.*discharged ([0-9]+).*/\1/' <<<"$line")
grep -q "outlet open" <<<"$line" || { echo "outlet not open"; exit 1; }
(( discharged > 0 )) || { echo "nothing discharged"; exit 1; }
echo "ok: exported $out ($size), $discharged discharged"
