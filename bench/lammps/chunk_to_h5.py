#!/usr/bin/python3
"""chunk_to_h5.py: a LAMMPS fix ave/chunk output of vy per height bin (spacetime.in) -> an HDF5
spacetime file that `silo analyze` reads: /spacetime/vy [time x height] (NaN = empty bin),
/spacetime/time (s since the opening), /spacetime/height (bin centres, m). No /scene group: the file
was not made by silo; the root attributes say what made it.

  /usr/bin/python3 bench/lammps/chunk_to_h5.py CHUNK OUT.h5 --dt 1e-4 [--every 1] [--float64]
        [--attr key=value]... [--attrs-from EARLIER.h5]

Needs Debian's python3-numpy and python3-h5py (scripts/install-deps.sh). --every K keeps every K-th
sample (time decimation, recorded in the attribute `decimation`). Values given with --attr are stored
as float64 when they parse as numbers, else as strings. --attrs-from copies the root attributes of an
earlier conversion of the same recording (e.g. to decimate a kept chunk file again: --every 2).
"""
import argparse
import sys

import h5py
import numpy as np


def read_chunks(path):
    """Returns (steps [T], centres [H], count [T x H], vy [T x H]) of a fix ave/chunk file with one
    value column (vy) and a fixed number of chunks."""
    with open(path) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    if not lines:
        raise SystemExit(f"{path}: no samples")
    n = int(lines[0].split()[1])
    block = n + 1
    t = len(lines) // block  # a run cut short may leave a partial last block: drop it
    if t == 0:
        raise SystemExit(f"{path}: not one whole sample ({len(lines)} lines, {n} chunks)")
    steps = np.empty(t, dtype=np.int64)
    for k in range(t):
        head = lines[k * block].split()
        if len(head) != 3 or int(head[1]) != n:
            raise SystemExit(f"{path}: sample {k} has header {head!r}, expected 'step {n} count'")
        steps[k] = int(head[0])
    body = "".join(ln for k in range(t) for ln in lines[k * block + 1:(k + 1) * block])
    rows = np.array(body.split(), dtype=np.float64)
    if rows.size != t * n * 4:
        raise SystemExit(f"{path}: expected 4 columns (chunk coord count vy) per bin")
    rows = rows.reshape(t, n, 4)
    return steps, rows[0, :, 1].copy(), rows[:, :, 2], rows[:, :, 3]


def parse_value(v):
    try:
        return float(v)
    except ValueError:
        return v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("chunk")
    ap.add_argument("out")
    ap.add_argument("--dt", type=float, required=True, help="LAMMPS time step, s (time = step * dt)")
    ap.add_argument("--every", type=int, default=1, help="keep every K-th sample")
    ap.add_argument("--float64", action="store_true", help="store vy as float64 (default float32)")
    ap.add_argument("--attr", action="append", default=[], help="root attribute key=value")
    ap.add_argument("--attrs-from", help="copy the root attributes of this HDF5 file first")
    a = ap.parse_args()

    steps, centres, count, vy = read_chunks(a.chunk)
    vy = np.where(count > 0, vy, np.nan)
    keep = slice(None, None, max(1, a.every))
    steps, vy = steps[keep], vy[keep]
    time = steps * a.dt
    dtype = np.float64 if a.float64 else np.float32
    with h5py.File(a.out, "w") as f:
        g = f.create_group("spacetime")
        rows = max(1, min(len(time), 65536 // (4 * len(centres))))
        d = g.create_dataset("vy", data=vy.astype(dtype), chunks=(rows, len(centres)), shuffle=True,
                             compression="gzip", compression_opts=9)
        d.attrs["units"] = "m/s"
        d.attrs["empty_bins"] = "NaN"
        d = g.create_dataset("time", data=time)
        d.attrs["units"] = "s"
        d.attrs["origin"] = "the opening of the outlet"
        d = g.create_dataset("height", data=centres)
        d.attrs["units"] = "m"
        if a.attrs_from:
            with h5py.File(a.attrs_from, "r") as src:
                for k, v in src.attrs.items():
                    f.attrs[k] = v
        for kv in a.attr:
            k, _, v = kv.partition("=")
            f.attrs[k.strip()] = parse_value(v.strip())
        f.attrs["decimation"] = (f"every {a.every} samples of the recording" if a.every > 1 else "none")
        f.attrs["sample_interval_s"] = float(time[1] - time[0]) if len(time) > 1 else float("nan")
        f.attrs["converted_by"] = "bench/lammps/chunk_to_h5.py"
    print(f"chunk_to_h5: {a.out}: {len(time)} samples x {len(centres)} bins, t = {time[0]:g}..{time[-1]:g} s, "
          f"{np.isnan(vy).mean() * 100:.1f}% empty", file=sys.stderr)


if __name__ == "__main__":
    main()
