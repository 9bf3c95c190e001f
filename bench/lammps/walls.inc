# walls.inc: define the silo walls as fixes (included; the caller unfixes wside wfront wback wfloor first
# if they exist). Needs W, D, depth, Ewall, ein, nu, ktw, mu and floor = closed | open.
#   side walls x = 0 and x = W (one fix: a particle can only touch the nearer one, W >> d)
#   front z = 0 and back z = depth as TWO fixes: one fix with "zplane 0 depth" only sees the nearer
#     wall, and a compressed particle (overlap > (depth-d)/2 = 0.05 d per side) can touch both
#   floor closed: the plug, one flat plane y = 0 over the whole width
#   floor open:   two region blocks y in [-1, 0] left and right of the outlet [W/2-D/2, W/2+D/2]; the
#                 blocks' top edges at y = 0 are the outlet corners (region surface = closest point).
#                 The fluid side is the INTERSECTION of the two blocks' outsides: a "union" of the blocks
#                 (with side out on either level) gives no floor contacts or NaNs in this version
#                 (tested: particles fall through / blow up), "intersect" of two side-out blocks works.
# QUIRK (LAMMPS 29Sep2021): fix wall/gran converts the tsuji coefficient in init(), i.e. on EVERY init
# (each run without "pre no", write_data, balance ...). Define walls right before the one run that
# uses them, after write_data/balance, and redefine them (unfix + include) before any later "pre yes" run.
variable wallmodel string "granular hertz/material ${Ewall} ${ein} ${nu} damping tsuji tangential mindlin ${ktw} 1.0 ${mu}"
fix wside  all wall/gran ${wallmodel} xplane 0.0 ${W}
fix wfront all wall/gran ${wallmodel} zplane 0.0 NULL
fix wback  all wall/gran ${wallmodel} zplane NULL ${depth}
if "${floor} == closed" then &
  "fix wfloor all wall/gran ${wallmodel} yplane 0.0 NULL" &
else &
  "region floorL block -1.0 $(v_W/2-v_D/2) -1.0 0.0 -1.0 $(v_depth+1) side out units box" &
  "region floorR block $(v_W/2+v_D/2) $(v_W+1) -1.0 0.0 -1.0 $(v_depth+1) side out units box" &
  "region floorLR intersect 2 floorL floorR" &
  "fix wfloor all wall/gran/region ${wallmodel} region floorLR"
