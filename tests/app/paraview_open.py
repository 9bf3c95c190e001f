"""Open a silo run's VTK files with ParaView's own readers and compare them with its run.h5.

    pvpython --force-offscreen-rendering tests/app/paraview_open.py RUN_DIR

frames.pvd through ParaView's PVDReader (its time steps, and per time step the number of points and
the point arrays), spacetime.vti through XMLImageDataReader (extent and arrays, and vy value for value).
Only readers run: nothing is drawn. With h5py importable inside pvpython (Debian's pvpython is the system
python3: python3-h5py), everything is compared with run.h5; without it, only the files among themselves.
Exit status 0 if every check holds, 1 otherwise; one line per check.

SILO_PARAVIEW_PYTHONPATH, if set, is put first on sys.path before paraview is imported: for a
python3-paraview unpacked beside Debian's python3-vtk9 (the two packages conflict; docs/outputs.md).
"""
import os
import sys

if os.environ.get("SILO_PARAVIEW_PYTHONPATH"):
    sys.path.insert(0, os.environ["SILO_PARAVIEW_PYTHONPATH"])

from paraview import servermanager  # noqa: E402
from paraview.simple import OpenDataFile, UpdatePipeline, XMLImageDataReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def main(run_dir):
    try:
        import h5py
        store = h5py.File(os.path.join(run_dir, "run.h5"), "r")
    except ImportError:
        store = None
        print("note: h5py is not importable in pvpython; comparing the VTK files among themselves only")

    pvd = OpenDataFile(os.path.join(run_dir, "frames.pvd"))
    print("frames.pvd opened with " + pvd.GetXMLName())
    times = list(pvd.TimestepValues)
    print("TimestepValues: %d, from %.6g to %.6g s" % (len(times), times[0], times[-1]))
    frame_names = sorted(store["frames"].keys()) if store else None
    if store:
        stored_times = [float(store["frames"][n].attrs["time_s"]) for n in frame_names]
        check(len(times) == len(frame_names), "%d time steps = %d /frames groups" % (len(times), len(frame_names)))
        check(np.allclose(times, stored_times, rtol=0, atol=1e-12), "time steps = /frames/N time_s")
    expected = {"velocity", "speed", "vy", "tag", "radius"}
    for k, t in enumerate(times):
        UpdatePipeline(time=t, proxy=pvd)
        info = pvd.GetDataInformation()
        n = info.GetNumberOfPoints()
        names = set(pvd.PointData.keys())
        line = "t = %.4g s: %d points, point arrays %s" % (t, n, ",".join(sorted(names)))
        ok = expected <= names
        if store:
            g = store["frames"][frame_names[k]]
            ok = ok and n == g["x"].shape[0]
            data = servermanager.Fetch(pvd)
            pts = vtk_to_numpy(data.GetPoints().GetData())
            vy = vtk_to_numpy(data.GetPointData().GetArray("vy"))
            ok = ok and np.allclose(pts[:, 0], g["x"][:], rtol=1e-6, atol=1e-6) and np.allclose(pts[:, 1], g["y"][:], rtol=1e-6, atol=1e-6)
            ok = ok and np.allclose(vy, g["vy"][:], rtol=1e-6, atol=1e-6)
            line += " (= /frames/%s: count, x, y, vy)" % frame_names[k]
        check(ok, line)

    vti = XMLImageDataReader(FileName=[os.path.join(run_dir, "spacetime.vti")])
    UpdatePipeline(proxy=vti)
    extent = vti.GetDataInformation().GetExtent()
    dims = (extent[1] - extent[0] + 1, extent[3] - extent[2] + 1)
    names = sorted(vti.PointData.keys())
    print("spacetime.vti: %d x %d points (time x height), point arrays %s" % (dims[0], dims[1], ",".join(names)))
    check("vy_m_per_s" in names, "spacetime.vti has vy_m_per_s")
    if store:
        vy = store["spacetime"]["vy"][:]
        check(dims == vy.shape, "dimensions %s = /spacetime/vy shape %s" % (dims, vy.shape))
        image = servermanager.Fetch(vti)
        got = vtk_to_numpy(image.GetPointData().GetArray("vy_m_per_s")).reshape(dims[1], dims[0]).T
        check(np.array_equal(got, vy, equal_nan=True), "vy_m_per_s = /spacetime/vy, value for value")
        origin, spacing = image.GetOrigin(), image.GetSpacing()
        t, h = store["spacetime"]["time"][:], store["spacetime"]["height"][:]
        check(abs(origin[0] - t[0]) < 1e-12 and abs(origin[0] + spacing[0] * (len(t) - 1) - t[-1]) < 1e-9,
              "x axis = /spacetime/time (%.6g to %.6g s)" % (t[0], t[-1]))
        check(abs(origin[1] - h[0]) < 1e-12 and abs(origin[1] + spacing[1] * (len(h) - 1) - h[-1]) < 1e-9,
              "y axis = /spacetime/height (%.6g to %.6g m)" % (h[0], h[-1]))
    print("paraview_open: %s" % ("all checks passed" if not failures else "%d FAILED" % len(failures)))
    return 0 if not failures else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: pvpython tests/app/paraview_open.py RUN_DIR")
    sys.exit(main(sys.argv[1]))
