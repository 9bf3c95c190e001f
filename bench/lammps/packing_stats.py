#!/usr/bin/env python3
"""packing_stats.py DATA [W depth]: is a settled packing relaxed? (pure Python, no numpy)
Reads a LAMMPS atom_style sphere data file (Atoms: id type diameter density x y z) and prints JSON:
particle-particle overlap delta/d (median, p95, max), wall overlaps (front/back z walls, side walls,
floor y = 0), mean pp coordination number, fill height, bulk volume fraction phi (spheres in the band
0.2..0.8 of the fill height over the band's box volume W*h*depth), rms |z - depth/2|."""
import json, math, sys
from collections import defaultdict

def read_atoms(path):
    atoms, box, sec = [], {}, None
    for line in open(path):
        s = line.split("#")[0].strip()
        if not s:
            continue
        p = s.split()
        if len(p) == 4 and p[2].endswith("lo") and p[3].endswith("hi"):
            box[p[2][0]] = (float(p[0]), float(p[1]))
            continue
        if p[0] in ("Atoms", "Velocities"):
            sec = p[0]
            continue
        if sec == "Atoms" and len(p) >= 7:
            atoms.append((float(p[2]) / 2, float(p[4]), float(p[5]), float(p[6])))
    return atoms, box

def pct(xs, q):
    if not xs:
        return 0.0
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))]

def main():
    atoms, box = read_atoms(sys.argv[1])
    W = float(sys.argv[2]) if len(sys.argv) > 2 else box["x"][1]
    depth = float(sys.argv[3]) if len(sys.argv) > 3 else box["z"][1]
    cell = 1.1 * 2 * max(a[0] for a in atoms)
    grid = defaultdict(list)
    for i, (r, x, y, z) in enumerate(atoms):
        grid[(int(x // cell), int(y // cell))].append(i)
    pp, contacts = [], [0] * len(atoms)
    for (cx, cy), members in grid.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                other = grid.get((cx + dx, cy + dy))
                if not other:
                    continue
                for i in members:
                    ri, xi, yi, zi = atoms[i]
                    for j in other:
                        if j <= i:
                            continue
                        rj, xj, yj, zj = atoms[j]
                        d = math.sqrt((xi - xj) ** 2 + (yi - yj) ** 2 + (zi - zj) ** 2)
                        if d < ri + rj:
                            pp.append((ri + rj - d) / (ri + rj))
                            contacts[i] += 1
                            contacts[j] += 1
    fb = [max(r - z, r - (depth - z)) / (2 * r) for r, x, y, z in atoms if min(z, depth - z) < r]
    side = [max(r - x, r - (W - x)) / (2 * r) for r, x, y, z in atoms if min(x, W - x) < r]
    floor = [(r - y) / (2 * r) for r, x, y, z in atoms if 0 < y < r]
    ys = sorted(a[2] for a in atoms)
    top = pct(ys, 0.99)
    lo, hi = 0.2 * top, 0.8 * top
    vol = sum(4.0 / 3.0 * math.pi * r ** 3 for r, x, y, z in atoms if lo <= y < hi)
    zdev = math.sqrt(sum((z - depth / 2) ** 2 for r, x, y, z in atoms) / len(atoms))
    print(json.dumps({
        "particles": len(atoms), "pp_contacts": len(pp),
        "pp_overlap_over_d": {"median": pct(pp, 0.5), "p95": pct(pp, 0.95), "max": max(pp, default=0)},
        "front_back_wall_contacts": len(fb),
        "front_back_overlap_over_d": {"median": pct(fb, 0.5), "max": max(fb, default=0)},
        "side_wall_contacts": len(side), "floor_contacts": len(floor),
        "coordination_pp_mean": 2 * len(pp) / len(atoms),
        "fill_height_p99_m": top, "phi_bulk_0.2_0.8": vol / (W * (hi - lo) * depth),
        "rms_z_offset_from_midplane_m": zdev}, indent=1))

if __name__ == "__main__":
    main()
