#!/usr/bin/python3
"""Reading a silo run from Python: run.h5 with h5py and xarray, and summary.json (docs/python.md).

    /usr/bin/python3 docs/examples/read_run.py RUN_DIR [PLOT_DIR]

RUN_DIR is a `silo run --out` folder (run.h5 + summary.json). The plot goes to PLOT_DIR (default: a new
temporary directory). Every step asserts what it read, so the ctest `python_read_run_example` (a run of
tests/app/scenes/tiny.toml) fails if the file stops being what docs/python.md promises.
Debian 12: python3-h5py, python3-xarray, python3-h5netcdf, python3-matplotlib (scripts/install-deps.sh).
"""
import json
import os
import sys
import tempfile

import h5py
import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

run_dir = sys.argv[1]
plot_dir = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="silo-plot-")
path = os.path.join(run_dir, "run.h5")

# --- h5py: plain numpy arrays, units in attributes -------------------------------------------------
with h5py.File(path, "r") as f:
    assert f.attrs["silo_format"] == "silo-run-2", f.attrs["silo_format"]

    # The scene: numbers, plain text, lists as float64 arrays.
    scene = dict(f["scene"].attrs)
    print("scene", scene["name"], "E =", scene["particles.youngs_modulus_pa"], "Pa")
    assert isinstance(scene["name"], str) and not scene["name"].startswith('"')
    assert isinstance(scene["render.zoom_m"], np.ndarray) and scene["render.zoom_m"].dtype == np.float64

    # The spacetime diagram: vy[time, height]; units and descriptions are fixed-length strings (bytes).
    st = f["spacetime"]
    vy, t, y = st["vy"][...], st["time"][...], st["height"][...]
    units = {name: st[name].attrs["units"].decode() for name in ("vy", "time", "height")}
    print("spacetime", vy.shape, units)
    assert vy.shape == (t.size, y.size), (vy.shape, t.size, y.size)
    assert units == {"vy": "m/s", "time": "s", "height": "m"}, units
    assert st["vy"].attrs["description"].decode()
    # time and height are the dimension scales of vy (what xarray reads as its coordinates).
    assert st["vy"].dims[0][0].name == "/spacetime/time" and st["vy"].dims[1][0].name == "/spacetime/height"

    # Every dataset says its unit ("1" dimensionless, "" for tags and ids).
    missing = []
    f.visititems(lambda name, obj: missing.append(name) if isinstance(obj, h5py.Dataset) and "units" not in obj.attrs else None)
    assert not missing, missing

    # Discharge: one row per particle that left; the rate from a straight line through N(t).
    exit_time_s = f["discharge/time"][...]
    count = f["discharge/count"][...]
    assert exit_time_s.size == count.size and exit_time_s.size >= 2, exit_time_s.size
    assert np.all(np.diff(exit_time_s) >= 0) and np.array_equal(count, np.arange(1, count.size + 1))
    rate_per_s = np.polyfit(exit_time_s, count, 1)[0]
    print(f"discharge: {count.size} exits, rate {rate_per_s:.1f} /s from a line fit")
    assert rate_per_s > 0, rate_per_s

    # A frame: the particles still in the silo, by tag.
    frames = sorted(f["frames"].keys())
    assert frames, "no frames (output.store_frames off?)"
    frame = f["frames"][frames[-1]]
    x, yy, vyp, radius = (frame[k][...] for k in ("x", "y", "vy", "radius"))
    print(f"frame {frames[-1]} at t = {frame.attrs['time_s']:.3f} s: {x.size} particles, mean radius {radius.mean():.3g} m")
    assert x.size == yy.size == vyp.size == radius.size == frame["tag"].size
    assert frame["x"].attrs["units"] == b"m" and frame["vy"].attrs["units"] == b"m/s"

    # The waves: attributes whose names end in their unit, NaN when not measured.
    waves = dict(f["waves"].attrs)
    print("flow waves: speed", waves["speed_m_per_s"], "+-", waves["speed_err_m_per_s"], "m/s;",
          len(f["waves/fronts/id"]), "fronts")
    for name in ("speed_m_per_s", "speed_err_m_per_s", "frequency_hz", "wavelength_m", "front_speed_err_m_per_s"):
        assert name in waves, name
    fronts = {k: f["waves/fronts"][k][...] for k in f["waves/fronts"]}  # parallel columns, one row per front
    assert len({v.size for v in fronts.values()}) == 1 and "death_time_s" in fronts, fronts.keys()

# --- summary.json: the same numbers under the same names ------------------------------------------
with open(os.path.join(run_dir, "summary.json")) as s:
    summary = json.load(s)
print("summary:", summary["particles_discharged"], "discharged; status", summary["status"])
assert summary["particles_discharged"] == count.size
assert summary["scene"]["name"] == scene["name"]
rate = summary["discharge"]["rate_per_s"]  # null (None) when unresolved, with the reason
assert rate is None or rate > 0, rate
assert summary["waves"]["speed_m_per_s"] is not None or summary["waves"]["speed_unresolved_reason"]
assert summary["scene"]["particles.youngs_modulus_pa"] == scene["particles.youngs_modulus_pa"]
for name, value in waves.items():  # every /waves number has its twin in summary.json
    assert name in summary["waves"] or name == "front_count", name
    json_value = summary["waves"].get(name)
    if isinstance(value, float) and isinstance(json_value, float):
        assert np.isclose(value, json_value), (name, value, json_value)

# --- xarray: the spacetime as a labelled DataArray -------------------------------------------------
ds = xr.open_dataset(path, group="spacetime", engine="h5netcdf")
da = ds["vy"]
print(da.dims, dict(da.sizes), da.attrs["units"])
assert da.dims == ("time", "height"), da.dims
assert "time" in da.coords and "height" in da.coords
assert np.array_equal(da["time"].values, t) and np.array_equal(da["height"].values, y)
assert da.attrs["units"] == "m/s" and da["height"].attrs["units"] == "m"
profile = da.mean("time")  # the mean vy per height, one line
assert profile.dims == ("height",)
at_10_m = da.sel(height=10.0, method="nearest")  # vy(t) at one height
assert at_10_m.dims == ("time",)
discharge = xr.open_dataset(path, group="discharge", engine="h5netcdf")
assert discharge["count"].dims == ("time",) and discharge.sizes["time"] == count.size
frame_ds = xr.open_dataset(path, group="frames/" + frames[-1], engine="h5netcdf")
assert frame_ds["x"].dims == ("tag",) and frame_ds.sizes["tag"] == x.size

# A plot: the spacetime diagram, height up, time across.
fig, ax = plt.subplots(figsize=(6, 3))
da.T.plot(ax=ax, cmap="RdBu_r", cbar_kwargs={"label": "vy (m/s)"})
ax.set_xlabel("time (s)")
ax.set_ylabel("height (m)")
png = os.path.join(plot_dir, "spacetime_vy.png")
fig.tight_layout()
fig.savefig(png, dpi=80)
ds.close()
assert os.path.getsize(png) > 1000, png
print("plot:", png)
print("read_run.py: all checks passed")
