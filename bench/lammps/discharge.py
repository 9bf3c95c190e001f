#!/usr/bin/env python3
"""discharge.py LOG [t_skip_s]: discharge rate from a settle.in log (drain thermo: step time atoms exited ...).
Fits exited = rate * t + c over t >= t_skip after the opening (default 1 s, skips the start-up transient)."""
import sys

def drain_rows(path):
    rows, on, header = [], False, None
    for line in open(path):
        if line.startswith("DRAIN start"):
            on = True
            continue
        if not on:
            continue
        parts = line.split()
        if parts[:4] == ["Step", "Time", "Atoms", "v_exited"]:
            header = parts
            continue
        if header and len(parts) == len(header):
            try:
                rows.append([float(p) for p in parts])
            except ValueError:
                header = None
    return rows

def main():
    rows = drain_rows(sys.argv[1])
    t_skip = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
    t0 = rows[0][1]  # the drain's first row (LAMMPS keeps counting time after reset_timestep)
    pts = [(r[1] - t0, r[3]) for r in rows if r[1] - t0 >= t_skip]
    if len(pts) < 3:
        sys.exit("not enough drain rows after t_skip")
    n = len(pts)
    mt = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mt) ** 2 for p in pts)
    sxy = sum((p[0] - mt) * (p[1] - my) for p in pts)
    rate = sxy / sxx
    resid = [p[1] - (my + rate * (p[0] - mt)) for p in pts]
    s2 = sum(r * r for r in resid) / max(n - 2, 1)
    err = (s2 / sxx) ** 0.5
    print(f'{{"discharge_rate_particles_per_s": {rate:.4f}, "error_particles_per_s": {err:.4f}, '
          f'"fit_from_s": {t_skip}, "fit_to_s": {pts[-1][0]}, "exited_total": {rows[-1][3]:.0f}}}')

if __name__ == "__main__":
    main()
