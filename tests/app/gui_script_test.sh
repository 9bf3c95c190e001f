#!/usr/bin/env bash
# silo gui under a virtual display with a scripted interaction: open the outlet, run two simulated
# seconds (enough exits for a rate), export the frame. Passes when the frame is a PNG of the window's frame size, particles
# have left through the outlet (the discharge count rose from 0), and the window's readout reports the
# same live numbers as silo run: a measured discharge rate with its error, and the flow waves and the
# static front (measured, or "unresolved (reason)").
set -euo pipefail
silo="$1"; scene="$2"; out="$3"
rm -f "$out"
report=$(xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "$silo" gui "$scene" \
         --script "click:Open outlet;until:2.0;export:$out;quit" | grep '^silo gui:')
echo "$report"
line=$(grep '^silo gui: t = ' <<<"$report")
[[ -s "$out" ]] || { echo "no exported frame at $out"; exit 1; }
[[ "$(head -c 8 "$out" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] || { echo "not a PNG"; exit 1; }
# PNG IHDR: width and height are big-endian at bytes 16..23; the GUI's frame is 960 x 720.
size=$(od -An -tu1 -j16 -N8 "$out" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')
[[ "$size" == "960 720" ]] || { echo "frame is $size, expected 960 720"; exit 1; }
discharged=$(sed -E 's/.*discharged ([0-9]+).*/\1/' <<<"$line")
grep -q "outlet open" <<<"$line" || { echo "outlet not open"; exit 1; }
(( discharged > 0 )) || { echo "nothing discharged"; exit 1; }
rate=$(grep '^silo gui: discharge rate' <<<"$report") || { echo "no discharge rate line"; exit 1; }
grep -Eq 'discharge rate [0-9.e+-]+ \+/- [0-9.e+-]+ /s$' <<<"$rate" || { echo "discharge rate not measured: $rate"; exit 1; }
flow=$(grep '^silo gui: flow waves:' <<<"$report") || { echo "no flow-wave line"; exit 1; }
grep -Eq 'speed ([0-9.e+-]+ \+/- [0-9.e+-]+ m/s|unresolved \(.+\)); frequency ([0-9.e+-]+|unresolved \(.+\))' <<<"$flow" \
  || { echo "flow-wave readout malformed: $flow"; exit 1; }
grep -Eq '^silo gui: static front: [0-9]+ fronts; speed ([0-9.e+-]+ \+/- [0-9.e+-]+ m/s|unresolved \(.+\))$' <<<"$report" \
  || { echo "no static-front line"; exit 1; }
echo "ok: exported $out ($size), $discharged discharged; $rate"
