#!/usr/bin/python3
"""Error of a hydrostatic-tank run against p = rho0 g (H - y), H from the fluid's mass.

Usage: tools/hydrostatic_error.py RUN_DIR [--depth H] [--g G]
Prints one CSV line per snapshot: time, pressure L2_rel, max|u|/sqrt(gH), rms|u|/sqrt(gH).
"""
import argparse
import glob
import os

import h5py
import numpy as np


def errors(path, depth, g, rho0):
    with h5py.File(path, "r") as f:
        fluid = f["kind"][...] == 0
        y = f["y"][...][fluid].astype(float)
        p = f["p"][...][fluid].astype(float)
        v = np.hypot(f["vx"][...][fluid], f["vy"][...][fluid]).astype(float)
        t = float(f.attrs["time"])
    pe = rho0 * g * (depth - y)
    l2 = np.sqrt(((p - pe) ** 2).sum() / (pe ** 2).sum())
    ug = np.sqrt(g * depth)
    return t, l2, v.max() / ug, np.sqrt((v ** 2).mean()) / ug


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--depth", type=float, default=0.5, help="water depth H [m] (default 0.5)")
    ap.add_argument("--g", type=float, default=9.81, help="gravity [m/s^2]")
    ap.add_argument("--rho0", type=float, default=1000.0, help="reference density [kg/m^3]")
    a = ap.parse_args()
    snaps = sorted(glob.glob(os.path.join(a.run, "snap_*.h5")))
    if not snaps:
        raise SystemExit(f"{a.run}: no snap_*.h5 files")
    print("time_s,pressure_L2_rel,max_u_over_sqrt_gH,rms_u_over_sqrt_gH")
    for s in snaps[1:]:
        print("%.6g,%.6g,%.6g,%.6g" % errors(s, a.depth, a.g, a.rho0))


if __name__ == "__main__":
    main()
