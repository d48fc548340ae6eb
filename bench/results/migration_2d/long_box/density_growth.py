#!/usr/bin/env python3
"""The fluid's density deviations in each snapshot of one or more runs (bench/results/
migration_2d/README.md, "Box length"): max |rho/rho0 - 1| over the fluid, the same beyond 20 dp
of the body's centre, and the std of the density averaged in 5 dp bins along x (the channel's
axial acoustic modes). Prints a table and writes density_growth.csv here.
usage: density_growth.py LABEL=RUN [LABEL=RUN ...]   (RUN: a run folder with snap_*.h5)"""
import csv
import glob
import os
import sys

import h5py
import numpy as np

RHO0, DP = 1130.0, 0.0007


def row(path):
    with h5py.File(path, "r") as f:
        kind, x, y, rho = (f[k][:] for k in ("kind", "x", "y", "rho"))
        t = float(f.attrs["time"]) if "time" in f.attrs else float("nan")
    length = round((x.max() + DP / 2) / DP) * DP
    bodies = np.unique(kind[kind >= 2])
    if len(bodies) > 1:
        sys.exit(f"{path}: {len(bodies)} bodies; this script follows the one circle of the "
                 "box-length runs")
    body = kind >= 2
    fl = kind == 0
    dev = rho[fl] / RHO0 - 1.0
    if body.any():
        phase = np.exp(2j * np.pi * x[body] / length).mean()
        cx, cy = (np.angle(phase) / (2 * np.pi) * length) % length, y[body].mean()
        dx = (x[fl] - cx + length / 2) % length - length / 2
        far = np.hypot(dx, y[fl] - cy) > 20 * DP
    else:   # the channel alone: every particle is far from a body
        far = np.ones(dev.shape, bool)
    nb = int(round(length / (5 * DP)))
    b = np.minimum((x[fl] / length * nb).astype(int), nb - 1)
    axial = np.bincount(b, weights=dev, minlength=nb) / np.bincount(b, minlength=nb)
    return t, np.abs(dev).max(), np.abs(dev[far]).max(), axial.std()


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        sys.exit(__doc__)
    out = []
    for arg in argv[1:]:
        label, run = arg.rsplit("=", 1)
        files = sorted(glob.glob(os.path.join(run, "snap_*.h5")))[1:]
        files += glob.glob(os.path.join(run, "last_good.h5"))
        for path in files:
            t, dmax, dfar, ax = row(path)
            out.append((label, os.path.basename(path), t, dmax, dfar, ax))
            print(f"{label:24s} {os.path.basename(path):15s} t = {t:5.2f} s  max|drho| {dmax:.2e}"
                  f"  beyond 20 dp {dfar:.2e}  axial std {ax:.2e}")
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "density_growth.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label", "file", "t_s", "max_abs_drho", "max_abs_drho_beyond_20dp",
                    "axial_bin_std"])
        for r in out:
            w.writerow([r[0], r[1], f"{r[2]:.4f}", f"{r[3]:.3e}", f"{r[4]:.3e}", f"{r[5]:.3e}"])


if __name__ == "__main__":
    main(sys.argv)
