#!/usr/bin/env python3
"""The box-length answer (bench/results/migration_2d/README.md, "Box length"): the -0.5 release
at d/D = 0.25 (14 dp, held flow rate, shifting with the fix of 2026-12-24) in the 1.75 D box
(../d10_fixed/n050_*.csv) and in the 3.5 D box (L3.5D_fixed_20s_*.csv), and the same pair with
the torque fix of 2026-12-24 evening (../d10_torque/n050_*.csv, L3.5D_torque_20s_*.csv). Over
10-20 s: the mean
r/R with its std and drift, the drive's force over Poiseuille's 12 nu U / D^2 and its excess
times L / D (the same number if the circle's added resistance is a fixed drag per circle), and
the spin. Writes box_length.csv and box_length.png here.
usage: box_length.py"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

R, NU = 0.02, 5.75e-6
F_POISEUILLE = 12 * NU * 0.0503125 / (2 * R) ** 2
HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = (("1.75 D", 1.75, os.path.join(HERE, "..", "d10_fixed", "n050")),
        ("3.5 D", 3.5, os.path.join(HERE, "L3.5D_fixed_20s")),
        ("1.75 D, torque fix", 1.75, os.path.join(HERE, "..", "d10_torque", "n050")),
        ("3.5 D, torque fix", 3.5, os.path.join(HERE, "L3.5D_torque_20s")))


def columns(path, *keys):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [np.array([float(r[k]) for r in rows]) for k in keys]


def main(argv):
    if len(argv) > 1:
        sys.exit(__doc__)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    out = []
    for label, length, stem in RUNS:
        t, y, w = columns(stem + "_bodies.csv", "t_s", "y_m", "wz_rad_s")
        td, f = columns(stem + "_drive.csv", "t_s", "body_force_x_m_s2")
        r, force = y / R, f / F_POISEUILLE
        m, mf = (t >= 10) & (t <= 20), (td >= 10) & (td <= 20)
        row = (label, r[m].mean(), r[m].std(), np.polyfit(t[m], r[m], 1)[0], force[mf].mean(),
               (force[mf].mean() - 1.0) * length, w[m].mean())
        out.append(row)
        print(f"{label}: r/R {row[1]:+.4f} (std {row[2]:.4f}, drift {row[3]:+.4f} R/s), force "
              f"{row[4]:.4f} of Poiseuille's, excess x L/D {row[5]:.4f}, spin {row[6]:.3f} rad/s")
        ax[0].plot(t, r, label=label)
        ax[1].plot(td, force, label=label)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("r/R")
    ax[0].set_title("d/D = 0.25 released at r/R = -0.5, 14 dp, held flow rate")
    ax[1].set_ylim(0.95, 1.15)   # the start-up pressure waves of the first 0.3 s lie outside
    ax[1].axhline(1.0, color="k", lw=0.8, ls=":")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("drive force / Poiseuille's")
    for a in ax:
        a.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "box_length.png"), dpi=110)
    with open(os.path.join(HERE, "box_length.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["box", "mean_r_over_R_10_20s", "std", "drift_R_per_s", "force_over_poiseuille",
                     "force_excess_times_L_over_D", "mean_spin_rad_s"])
        for row in out:
            wr.writerow([row[0]] + [f"{v:.5f}" for v in row[1:]])


if __name__ == "__main__":
    main(sys.argv)
