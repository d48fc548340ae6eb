#!/usr/bin/env python3
"""Follows the liquid and the body particles next to the one circle of a box-length run
(bench/results/migration_2d/README.md, "Box length"), snapshot by snapshot:
  - body_excess_mean / _max: rho - rho0 [kg/m^3] of the circle's outer layer of particles
    (within 1 dp of its surface), and the same mean over the wall-side sector where the runs
    failed (95-140 degrees below the flow direction);
  - min_gap_dp: the smallest distance between a fluid particle within 4 dp of the surface and
    its nearest fluid neighbour, in dp (about 1 on the start lattice);
  - near_dev_max: the largest |rho/rho0 - 1| of those fluid particles.
Writes near_body.csv and near_body.png here (or NAME.csv / NAME.png).
usage: near_body.py [--out NAME] LABEL=RUN [LABEL=RUN ...]   (RUN: a folder with snap_*.h5)"""
import csv
import glob
import os
import sys

import h5py
import labelled_runs
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.spatial import cKDTree

RHO0, DP, RADIUS = 1130.0, 0.0007, 0.005


def snapshot_row(path):
    with h5py.File(path, "r") as f:
        kind, x, y, rho = (f[k][:] for k in ("kind", "x", "y", "rho"))
        t = float(f.attrs["time"])
    if len(np.unique(kind[kind >= 2])) != 1:
        sys.exit(f"{path}: this script follows the one circle of the box-length runs")
    body, fluid = kind >= 2, kind == 0
    # the periodic length from the lattice, and the circle's centre as the mean over the period
    length = round((x.max() + DP / 2) / DP) * DP
    phase = np.exp(2j * np.pi * x[body] / length).mean()
    cx, cy = (np.angle(phase) / (2 * np.pi) * length) % length, y[body].mean()
    dx = (x - cx + length / 2) % length - length / 2
    rc = np.hypot(dx, y - cy)
    below = np.degrees(np.arctan2(y - cy, dx))
    outer = body & (rc > RADIUS - DP)
    sector = outer & (below < -95.0) & (below > -140.0)
    near = fluid & (rc < RADIUS + 4 * DP)
    tree = cKDTree(np.c_[x[fluid], y[fluid]])
    gap, _ = tree.query(np.c_[x[near], y[near]], k=2)
    excess = rho - RHO0
    return {"t_s": t, "body_excess_mean": excess[outer].mean(),
            "body_excess_max": excess[outer].max(), "sector_excess_mean": excess[sector].mean(),
            "min_gap_dp": gap[:, 1].min() / DP,
            "near_dev_max": np.abs(rho[near] / RHO0 - 1.0).max()}


def main(argv):
    name, runs = labelled_runs.parse(argv, "near_body", __doc__)
    here = os.path.dirname(os.path.abspath(__file__))
    keys = ["t_s", "body_excess_mean", "body_excess_max", "sector_excess_mean", "min_gap_dp",
            "near_dev_max"]
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    with open(os.path.join(here, name + ".csv"), "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["label"] + keys)
        for label, run in runs:
            snaps = sorted(glob.glob(os.path.join(run, "snap_*.h5")))
            if not snaps:
                sys.exit(f"{run}: no snap_*.h5")
            rows = [snapshot_row(p) for p in snaps]
            for r in rows:
                w.writerow([label] + [f"{r[k]:.6g}" for k in keys])
            t = [r["t_s"] for r in rows]
            axes[0].plot(t, [r["sector_excess_mean"] for r in rows], label=label)
            axes[1].plot(t, [r["min_gap_dp"] for r in rows], label=label)
            axes[2].plot(t, [r["near_dev_max"] for r in rows], label=label)
            last = rows[-1]
            print(f"{label}: t = {last['t_s']:.3f} s, wall-side body excess "
                  f"{last['sector_excess_mean']:.2f} kg/m^3, min gap {last['min_gap_dp']:.2f} dp, "
                  f"max |drho| near {last['near_dev_max']:.2e}")
    axes[0].set_ylabel("body rho - rho0, wall side\n(kg/m^3)")
    axes[1].set_ylabel("min fluid spacing\nnear the circle (dp)")
    axes[2].set_ylabel("max |rho/rho0 - 1|\nnear the circle")
    axes[2].set_yscale("log")
    axes[2].set_xlabel("t (s)")
    axes[0].legend()
    axes[0].set_title("next to the d/D = 0.25 circle, 3.5 D box, c0 = 1.5 m/s")
    fig.tight_layout()
    fig.savefig(os.path.join(here, name + ".png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv)
