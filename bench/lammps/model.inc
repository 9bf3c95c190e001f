# model.inc: the contact model shared by every silo benchmark input (included, not run alone).
# Needs: E (Pa). Defines nu, ein, mu, Ewall, ktw and the pair style.
#   pair:  Hertz (hertz/material E, nu) + tsuji damping + Mindlin (k_t NULL = 8G*), mu = 0.5
#   tsuji input e_in = 0.5523652452 -> eta0 = 0.293195 (LAMMPS 29Sep2021 polynomial), measured e = 0.66
#   walls: LAMMPS 29Sep2021 fix wall/gran uses E*_wall = E/(2(1-nu)) and NULL k_t = E(2-nu)(1+nu)/4;
#          E_wall = E/(1+nu) and explicit k_t0 = 2E/((2-nu)(1+nu)) give the same-material wall of PHYSICS.md.
variable nu    equal 2.0/7.0
variable ein   equal 0.5523652452
variable mu    equal 0.5
variable Ewall equal ${E}/(1.0+${nu})
variable ktw   equal 2.0*${E}/((2.0-${nu})*(1.0+${nu}))
pair_style  granular
pair_coeff  * * hertz/material ${E} ${ein} ${nu} damping tsuji tangential mindlin NULL 1.0 ${mu}
