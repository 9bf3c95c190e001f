#!/usr/bin/python3
"""plot_spacetime.py: look at a spacetime file (/spacetime/{vy,time,height}) as a person would.

  /usr/bin/python3 bench/lammps/plot_spacetime.py FILE.h5 OUT.png [--window 0.05] [--smooth 0.01]
        [--t0 0 --t1 T] [--h0 0 --h1 H] [--edge 0.05] [--norm] [--lines "t0,h0,t1,h1;..."]

Three panels, time across, height up: vy (symmetric colour range, the 99.5th percentile of |vy|);
its anomaly vy - running mean over --window s per bin (centred); the anomaly smoothed in time over
--smooth s (the 1 ms anomaly in the flowing column is speckle; smoothed it shows the upward traces).
--norm divides each bin's anomaly by its rms (the waves fall off steeply with height). Colour ranges
are symmetric (the 99th percentile of |value|). The contour on every panel is the flowing-zone edge,
vy = -edge * v_G (v_G = sqrt(2 G d) from the file's attributes, else 9.8 m/s^2 and d = 1 m).
--lines draws reference lines (t0,h0)-(t1,h1) and labels them with their slope, m/s, to read speeds.
Needs Debian's python3-numpy, python3-h5py and python3-matplotlib.
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def running_mean(a, n):
    """Centred running mean over n samples along axis 0, NaN-aware (NaN where a bin is empty)."""
    if n <= 1:
        return a.copy()
    ok = np.isfinite(a)
    v = np.where(ok, a, 0.0)
    c = np.cumsum(np.vstack([np.zeros((1, a.shape[1])), v]), axis=0)
    k = np.cumsum(np.vstack([np.zeros((1, a.shape[1])), ok.astype(float)]), axis=0)
    t = a.shape[0]
    lo = np.clip(np.arange(t) - n // 2, 0, t)
    hi = np.clip(np.arange(t) + (n - n // 2), 0, t)
    s = c[hi] - c[lo]
    m = k[hi] - k[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        out = s / m
    out[~ok] = np.nan
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("out")
    ap.add_argument("--window", type=float, default=0.05, help="running-mean window of the anomaly, s")
    ap.add_argument("--smooth", type=float, default=0.01, help="time smoothing of the third panel, s")
    ap.add_argument("--t0", type=float)
    ap.add_argument("--t1", type=float)
    ap.add_argument("--h0", type=float, default=0.0)
    ap.add_argument("--h1", type=float)
    ap.add_argument("--edge", type=float, default=0.05, help="flowing-zone edge: vy = -edge * v_G")
    ap.add_argument("--norm", action="store_true", help="divide each bin's anomaly by its rms")
    ap.add_argument("--lines", default="", help="reference lines t0,h0,t1,h1;... (labelled with their slope)")
    ap.add_argument("--title", default="")
    a = ap.parse_args()

    with h5py.File(a.file, "r") as f:
        vy = f["spacetime/vy"][...].astype(np.float64)
        t = f["spacetime/time"][...]
        h = f["spacetime/height"][...]
        attrs = dict(f.attrs)
    g = float(attrs.get("gravity_m_per_s2", 9.8))
    d = float(attrs.get("diameter_m", 1.0))
    vg = np.sqrt(2 * g * d)
    dt = float(np.median(np.diff(t)))
    filled = np.isfinite(vy).any(axis=0)
    top = h[filled].max() + 5 if filled.any() else h[-1]
    t0 = t[0] if a.t0 is None else a.t0
    t1 = t[-1] if a.t1 is None else a.t1
    h1 = top if a.h1 is None else a.h1
    ti = (t >= t0) & (t <= t1)
    hi = (h >= a.h0) & (h <= h1)

    anom = vy - running_mean(vy, max(1, int(round(a.window / dt))))
    if a.norm:
        rms = np.sqrt(np.nanmean(anom[ti] ** 2, axis=0))
        with np.errstate(invalid="ignore", divide="ignore"):
            anom = anom / rms
    smooth = running_mean(anom, max(1, int(round(a.smooth / dt))))
    vy_c, an_c, sm_c = vy[np.ix_(ti, hi)], anom[np.ix_(ti, hi)], smooth[np.ix_(ti, hi)]
    ext = [t[ti][0], t[ti][-1], h[hi][0], h[hi][-1]]

    def sym(x, q):
        v = np.nanpercentile(np.abs(x), q) if np.isfinite(x).any() else 1.0
        return v if v > 0 else 1.0

    fig, axes = plt.subplots(1, 3, figsize=(21, 7), constrained_layout=True, sharey=True)
    unit = "(rms units)" if a.norm else "m/s"
    panels = [(vy_c, sym(vy_c, 99.5), "vy, m/s"),
              (an_c, sym(an_c, 99), f"anomaly: vy - {a.window * 1e3:.0f} ms running mean, {unit}"),
              (sm_c, sym(sm_c, 99), f"anomaly smoothed over {a.smooth * 1e3:.0f} ms, {unit}")]
    lines = [tuple(float(v) for v in s.split(",")) for s in a.lines.split(";") if s.strip()]
    for ax, (z, r, label) in zip(axes, panels):
        im = ax.imshow(z.T, origin="lower", aspect="auto", extent=ext, cmap="RdBu_r", vmin=-r, vmax=r,
                       interpolation="nearest")
        fig.colorbar(im, ax=ax, label=label, shrink=0.9)
        ax.contour(t[ti], h[hi], np.nan_to_num(vy_c, nan=0.0).T, levels=[-a.edge * vg], colors="k",
                   linewidths=0.6)
        for (lt0, lh0, lt1, lh1) in lines:
            ax.plot([lt0, lt1], [lh0, lh1], "-", color="lime", lw=1.0)
            ax.text(lt1, lh1, f" {(lh1 - lh0) / (lt1 - lt0):.0f} m/s", color="lime", fontsize=9,
                    bbox=dict(facecolor="black", alpha=0.5, pad=1))
        ax.set_xlabel("time since opening, s")
        ax.grid(True, color="0.5", lw=0.3, alpha=0.6)
        ax.minorticks_on()
    axes[0].set_ylabel("height, m")
    e = attrs.get("youngs_modulus_pa", "?")
    axes[0].set_title(a.title or f"{a.file.split('/')[-1]}: E = {e} Pa, G = {g / 9.8:g} g; contour vy = "
                      f"-{a.edge:g} v_G (flowing-zone edge)")
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()
