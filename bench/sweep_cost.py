#!/usr/bin/env python3
"""sweep_cost.py SWEEP_DIR [--silo-psps X] [--lammps-psps Y]: what a sweep's runs cost, and the whole grid.

Reads SWEEP_DIR/sweep.json (silo sweep) and each finished run's summary.json. For the runs done it sums
the measured wall time, and the particle-steps of the drains (steps x the mean particle count) and of the
settles (each packing once: settle steps x particles.count; points that differ only in D share one).
It extrapolates the whole grid (every point and replica of the sweep file) from the mean cost per drain
and per settle, and gives the grid's time at two throughputs measured side by side on the same scene and
cores (docs/bench.md): silo's and LAMMPS's particle-steps/s (defaults: the paper scene on 2 cores,
24 Dec 2026, 4.38e7 and 6.34e6).
"""
import argparse, json, os, sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sweep_dir")
    ap.add_argument("--silo-psps", type=float, default=4.38e7)
    ap.add_argument("--lammps-psps", type=float, default=6.34e6)
    a = ap.parse_args()
    table = json.load(open(os.path.join(a.sweep_dir, "sweep.json")))
    sw = table["sweep"]
    grid_points, replicas = sw["points"], sw["replicas"]
    drains, wall, settles = [], 0.0, {}
    axes_seen = set()
    for row in table["rows"]:
        if row.get("status") != "completed":
            continue
        s = json.load(open(os.path.join(a.sweep_dir, row["dir"], "summary.json")))
        n0 = s["scene"]["particles.count"]
        n_mean = n0 - 0.5 * s["particles_discharged"]
        drains.append(s["steps"] * n_mean)
        wall += s["wall_time_s"]
        ax = dict(row["axes"])
        ax.pop("D", None)  # the packing does not depend on the outlet (the plug is in while settling)
        key = (tuple(sorted(ax.items())), row["seed"])
        settles[key] = s["settle"]["steps"] * n0
        axes_seen.add(tuple(sorted(dict(row["axes"]).items())))
    if not drains:
        sys.exit("no finished runs")
    runs = len(drains)
    # packings of the whole grid: the points without D, times the replicas
    d_values = {dict(k).get("D") for k in axes_seen}
    n_d = max(1, len(d_values)) if any("D" in dict(k) for k in axes_seen) else 1
    grid_runs = grid_points * replicas
    grid_packings = grid_runs // n_d if n_d > 1 else grid_runs
    drain_ps, settle_ps = sum(drains) / runs, sum(settles.values()) / len(settles)
    total_ps = grid_runs * drain_ps + grid_packings * settle_ps
    print(f"runs done: {runs} of {grid_runs} ({len(settles)} packings of {grid_packings}); measured wall {wall / 3600:.2f} h")
    print(f"per drain {drain_ps:.3g} particle-steps, per settle {settle_ps:.3g} (means over the runs done)")
    print(f"whole grid: {total_ps:.3g} particle-steps = {grid_runs} drains + {grid_packings} settles")
    for name, psps in (("silo", a.silo_psps), ("LAMMPS", a.lammps_psps)):
        print(f"  {name:6s} at {psps:.3g} particle-steps/s: {total_ps / psps / 3600:.1f} h")


if __name__ == "__main__":
    main()
