#!/usr/bin/python3
"""crop_h5.py IN.h5 OUT.h5 [--top-m H] [--every K] [--float16]: a smaller copy of a spacetime recording for the tests.

Keeps the height bins whose centres lie below H (the column: the rest of a tall silo is empty and only
costs bytes) and every K-th sample; /spacetime/{vy,time,height} as float32/float64 with shuffle + gzip 9,
and every root attribute of IN, plus `cropped_top_m`, `decimation` and `sample_interval_s` updated.
--float16 stores vy as IEEE half floats (3 significant digits: 5e-3 m/s at 5 m/s, far below the waves'
0.05-0.5 m/s), which halves the file again; silo reads them as doubles through HDF5's conversion.
Needs h5py and numpy (Debian: python3-h5py).
"""
import argparse

import h5py
import numpy as np

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("src")
p.add_argument("dst")
p.add_argument("--top-m", type=float, default=np.inf, help="keep bins with centres below this height (m)")
p.add_argument("--every", type=int, default=1, help="keep every K-th sample")
p.add_argument("--float16", action="store_true", help="store vy as half floats")
a = p.parse_args()

with h5py.File(a.src, "r") as f, h5py.File(a.dst, "w") as g:
    h = f["/spacetime/height"][:]
    t = f["/spacetime/time"][:]
    keep_h = h < a.top_m
    vy = f["/spacetime/vy"][:: a.every, keep_h]
    for k, v in f.attrs.items():
        g.attrs[k] = v
    g.attrs["cropped_top_m"] = float(a.top_m)
    g.attrs["decimation"] = f"every {a.every} (crop_h5.py; the recording's own: {f.attrs.get('decimation', 'none')})"
    g.attrs["sample_interval_s"] = float(f.attrs.get("sample_interval_s", np.median(np.diff(t)))) * a.every
    s = g.create_group("spacetime")
    g.attrs["vy_storage"] = "float16 (crop_h5.py --float16)" if a.float16 else "float32"
    s.create_dataset("vy", data=vy.astype(np.float16 if a.float16 else np.float32), shuffle=True, compression="gzip", compression_opts=9,
                     chunks=(min(256, vy.shape[0]), vy.shape[1]))
    s.create_dataset("time", data=t[:: a.every])
    s.create_dataset("height", data=h[keep_h])
    s["vy"].attrs["units"] = "m/s"
    s["time"].attrs["units"] = "s"
    s["height"].attrs["units"] = "m"
print(f"crop_h5: {a.dst}: {vy.shape[0]} samples x {vy.shape[1]} bins")
