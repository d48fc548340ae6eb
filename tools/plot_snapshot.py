#!/usr/bin/python3
"""Picture of a sluice snapshot (layout: docs/output.md).

usage: tools/plot_snapshot.py RUN_DIR_OR_H5 [--field speed|p|rho|vx] [--out PNG]

Given a run folder (or its sluice.xdmf), plots the snapshot with the largest time listed in RUN_DIR/sluice.xdmf (or,
without a usable index, the last snap_*.h5 by name) and writes RUN_DIR/final.png; given a .h5
file, writes the PNG beside it. 2D: the particles as they are; 3D: a side view on x-z (the last
axis is up). Fluid particles are coloured by the field, fixed boundary particles are grey, and
fluid particles whose value is NaN or infinite are red crosses.
Prints the path of the PNG.

Needs Debian's python3 with python3-h5py, python3-matplotlib and python3-numpy.
"""
import argparse
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import h5py  # noqa: E402

FIELDS = ("speed", "p", "rho", "vx")
KIND_BOUNDARY = 1


def latest_in_xdmf(run_dir):
    """The file of the grid with the largest time in sluice.xdmf, or None."""
    path = os.path.join(run_dir, "sluice.xdmf")
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return None
    best = None
    for grid in root.iter("Grid"):
        t, item = grid.find("Time"), grid.find("Geometry/DataItem")
        if t is None or item is None or not item.text:
            continue
        name = item.text.strip().split(":", 1)[0]
        time = float(t.get("Value", "nan"))
        if os.path.isfile(os.path.join(run_dir, name)) and (best is None or time > best[0]):
            best = (time, name)
    return os.path.join(run_dir, best[1]) if best else None


def pick_snapshot(target):
    """(snapshot file, default PNG path, scene name) for a run folder or a .h5 file."""
    if os.path.isfile(target) and target.endswith(".xdmf"):
        target = os.path.dirname(os.path.abspath(target))
    if os.path.isdir(target):
        run_dir = os.path.abspath(target)
        snap = latest_in_xdmf(run_dir)
        if snap is None:
            snaps = sorted(glob.glob(os.path.join(run_dir, "snap_*.h5")))
            if not snaps:
                sys.exit(f"{target}: no sluice.xdmf and no snap_*.h5 in this folder")
            snap = snaps[-1]
        return snap, os.path.join(run_dir, "final.png"), os.path.basename(run_dir)
    if not os.path.isfile(target):
        sys.exit(f"{target}: no such file or folder")
    snap = os.path.abspath(target)
    return snap, os.path.splitext(snap)[0] + ".png", os.path.basename(os.path.dirname(snap))


def text_attr(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def load(snap):
    """Positions (horizontal, up), kind, the fields and their units from one snapshot."""
    try:
        with h5py.File(snap, "r") as f:
            dim = int(f.attrs["dim"])
            data = {k: f[k][()].astype(np.float64) for k in ("x", "y", "vx", "vy", "rho", "p")}
            units = {k: text_attr(f[k].attrs.get("units", "")) for k in ("vx", "rho", "p")}
            if dim == 3:
                data["z"], data["vz"] = f["z"][()].astype(np.float64), f["vz"][()].astype(np.float64)
            kind = f["kind"][()]
            time = float(f.attrs["time"])
    except (OSError, KeyError) as e:
        sys.exit(f"{snap}: cannot read snapshot: {e}")
    speed2 = data["vx"] ** 2 + data["vy"] ** 2 + (data["vz"] ** 2 if dim == 3 else 0.0)
    values = {"speed": np.sqrt(speed2), "p": data["p"], "rho": data["rho"], "vx": data["vx"]}
    unit = {"speed": units["vx"], "p": units["p"], "rho": units["rho"], "vx": units["vx"]}
    up = data["z"] if dim == 3 else data["y"]
    return dim, data["x"], up, kind, values, unit, time


def marker_area(h, v, n, width_in):
    """Marker area in points^2 so that neighbouring particles about touch."""
    span_h = max(np.ptp(h), 1e-12) if n else 1.0
    span_v = max(np.ptp(v), 1e-12) if n else 1.0
    spacing = math.sqrt(span_h * span_v / max(n, 1))
    points_per_m = width_in * 72.0 / span_h
    return float(np.clip((spacing * points_per_m) ** 2, 0.05, 60.0))


def plot(snap, out, scene, field):
    dim, h, v, kind, values, unit, time = load(snap)
    n = len(h)
    wall = kind == KIND_BOUNDARY
    c = values[field]
    fig, ax = plt.subplots(figsize=(9, 6), dpi=150)
    s = marker_area(h, v, n, 6.5)
    if wall.any():
        ax.scatter(h[wall], v[wall], s=s, c="0.6", marker="o", linewidths=0, label="boundary")
    fluid = ~wall & np.isfinite(c)
    bad = ~wall & ~np.isfinite(c)  # e.g. in failed.h5, written when a run's health check fails
    if fluid.any():
        lo, hi = c[fluid].min(), c[fluid].max()
        sc = ax.scatter(h[fluid], v[fluid], s=s, c=c[fluid], cmap="viridis", vmin=lo,
                        vmax=hi if hi > lo else lo + 1e-12, marker="o", linewidths=0)
        label = f"{field} [{unit[field]}]" if unit[field] else field
        fig.colorbar(sc, ax=ax, label=label, shrink=0.85)
    if bad.any():
        ax.scatter(h[bad], v[bad], s=max(s, 4.0), c="red", marker="x", linewidths=0.8,
                   label=f"{field} not finite ({int(bad.sum())})")
        ax.legend(loc="upper right")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]" if dim == 3 else "y [m]")
    view = ", side view x-z" if dim == 3 else ""
    ax.set_title(f"{scene}: t = {time:.6g} s, {n} particles{view}")
    fig.tight_layout()
    try:
        fig.savefig(out)
    except OSError as e:
        sys.exit(f"{out}: cannot write: {e.strerror or e}")
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description="Picture of a sluice snapshot.")
    ap.add_argument("target", metavar="RUN_DIR_OR_H5")
    ap.add_argument("--field", choices=FIELDS, default="speed")
    ap.add_argument("--out", metavar="PNG")
    args = ap.parse_args(argv)
    snap, default_out, scene = pick_snapshot(args.target)
    out = args.out or default_out
    plot(snap, out, scene, args.field)
    print(out)


if __name__ == "__main__":
    main()
